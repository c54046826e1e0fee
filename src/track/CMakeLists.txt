target_sources(artseg_objects PRIVATE hand_gate.cpp hand_track.cpp person_proxy.cpp)
