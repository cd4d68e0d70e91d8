# lands with the foundation issue
include(GoogleTest)
add_subdirectory(smoothing)
