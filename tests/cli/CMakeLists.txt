add_subdirectory(validate)
add_subdirectory(turns)
add_subdirectory(plan)
add_subdirectory(batch)
