artseg_add_test(test_api test_status.cpp test_config.cpp)
# The public header compiles as strict C99 and links against the static library.
add_executable(test_c_header c_header_check.c)
target_link_libraries(test_c_header PRIVATE artseg::artseg)
set_target_properties(test_c_header PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
artseg_set_c_warnings(test_c_header)
add_test(NAME test_c_header COMMAND test_c_header)
