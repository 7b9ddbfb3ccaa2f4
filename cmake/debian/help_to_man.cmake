# Writes a gzipped manual page (section 1) from a program's --help text, so the page
# says what the program does today:
#   cmake -DPROGRAM=<binary> -DNAME=<name> -DSUMMARY=<one line> -DVERSION=<x.y.z>
#         -DOUTPUT=<name.1.gz> -P help_to_man.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help ERROR_VARIABLE help_err
  TIMEOUT 20)
string(APPEND help "${help_err}")
string(STRIP "${help}" help)
if(help STREQUAL "")
  message(FATAL_ERROR "${PROGRAM} --help printed nothing")
endif()
# roff: a backslash is written \e; a line starting with . or ' needs \& before it.
string(REPLACE "\\" "\\e" help "${help}")
string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
get_filename_component(dir "${OUTPUT}" DIRECTORY)
get_filename_component(page "${OUTPUT}" NAME_WLE)
file(MAKE_DIRECTORY "${dir}")
file(WRITE "${dir}/${page}"
  ".TH ${NAME} 1 \"\" \"Nubuck ${VERSION}\" \"User Commands\"\n"
  ".SH NAME\n${NAME} \\- ${SUMMARY}\n"
  ".SH DESCRIPTION\n.nf\n${help}\n.fi\n"
  ".SH SEE ALSO\nThe Nubuck user guide and API reference (./nubuck.sh docs in the source tree).\n")
execute_process(COMMAND gzip -9 -n -f "${dir}/${page}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${dir}/${page}")
endif()
