# `package`: install into a temporary prefix and build a sample and README.md's C++
# listings (warnings are errors) against it.
nubuck_add_test(package_install_and_use
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
  LABELS package
  TIMEOUT 600)

# `package`: the Debian packages (cmake/NubuckPackaging.cmake), unpacked and used. CPack
# installs from this build tree, like the listing tests build in it: hence the lock.
nubuck_add_test(package_deb
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh" "${PROJECT_BINARY_DIR}"
          "${PROJECT_SOURCE_DIR}" "${PROJECT_VERSION}"
  LABELS package
  TIMEOUT 600)
set_tests_properties(package_deb PROPERTIES RESOURCE_LOCK nubuck_build_tree)
