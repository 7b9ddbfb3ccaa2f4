# nubuck_guide_listings(<page.md> <out-dir> <names-var> <flags-var> <problems-var>)
#
# Finds the C++ listings of one guide page and writes each to <out-dir>/<name>.cpp (only
# when its text changed, so an unchanged listing is not rebuilt). A listing is a fenced
# ```cpp block right after a marker line that names it and says what it needs:
#
#   <!-- listing: gift_wrap run -->        a complete program, compiled and run headless
#   <!-- listing: cgal_hull cgal run -->   the same, linked with CGAL
#   <!-- listing: leda_hull leda -->       compiled where LEDA is installed
#
# Returns the names, their flags (a list of "name:flag,flag" entries) and, in
# <problems-var>, every ```cpp block without a marker: each listing of the guide must be
# a complete program the tests compile, so the guide cannot rot.
function(nubuck_guide_listings page out_dir names_var flags_var problems_var)
  file(READ "${page}" text)
  get_filename_component(page_name "${page}" NAME)
  set(names)
  set(flags)
  set(problems)
  set(fence "```cpp\n")
  string(LENGTH "${fence}" fence_length)
  set(offset 0)
  while(TRUE)
    string(SUBSTRING "${text}" ${offset} -1 rest)
    string(FIND "${rest}" "${fence}" start)
    if(start EQUAL -1)
      break()
    endif()
    math(EXPR block_start "${offset} + ${start}")
    # The marker must be the line right before the fence.
    string(SUBSTRING "${text}" 0 ${block_start} before)
    string(REGEX MATCH "<!-- listing: ([A-Za-z0-9_]+)([a-z ]*) -->\n$" marker "${before}")
    math(EXPR code_start "${block_start} + ${fence_length}")
    string(SUBSTRING "${text}" ${code_start} -1 code_rest)
    string(FIND "${code_rest}" "\n```" code_length)
    if(code_length EQUAL -1)
      list(APPEND problems "${page_name}: a ```cpp block is not closed")
      break()
    endif()
    math(EXPR offset "${code_start} + ${code_length} + 4")
    if(NOT marker)
      string(REGEX MATCHALL "\n" newlines "${before}")
      list(LENGTH newlines line)
      math(EXPR line "${line} + 1")
      list(APPEND problems
           "${page_name}:${line}: a ```cpp listing without a '<!-- listing: NAME ... -->' line")
      continue()
    endif()
    set(name "${CMAKE_MATCH_1}")
    string(STRIP "${CMAKE_MATCH_2}" listing_flags)
    string(REPLACE " " "," listing_flags "${listing_flags}")
    string(SUBSTRING "${code_rest}" 0 ${code_length} code)
    file(WRITE "${out_dir}/${name}.cpp.new" "// From docs/${page_name}; edit it there.\n${code}\n")
    file(COPY_FILE "${out_dir}/${name}.cpp.new" "${out_dir}/${name}.cpp" ONLY_IF_DIFFERENT)
    file(REMOVE "${out_dir}/${name}.cpp.new")
    list(APPEND names "${name}")
    list(APPEND flags "${name}:${listing_flags}")
  endwhile()
  set(${names_var} "${names}" PARENT_SCOPE)
  set(${flags_var} "${flags}" PARENT_SCOPE)
  set(${problems_var} "${problems}" PARENT_SCOPE)
endfunction()
