include(GoogleTest)
add_subdirectory(validation)
