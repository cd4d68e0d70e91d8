include(GoogleTest)
# lands with the foundation issue
add_subdirectory(exact)
