include(GoogleTest)
add_subdirectory(formulation)
add_subdirectory(app)
