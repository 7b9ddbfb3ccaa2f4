# `package`: install into a temporary prefix and build a sample against it.
nubuck_add_test(package_install_and_use
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
  LABELS package
  TIMEOUT 600)
