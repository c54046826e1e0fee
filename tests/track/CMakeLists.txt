artseg_add_test(test_track test_hand_gate.cpp test_hand_track.cpp)
