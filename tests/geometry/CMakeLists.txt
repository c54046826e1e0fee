artseg_add_test(test_geometry test_camera.cpp test_unit_vector.cpp test_joint.cpp)
