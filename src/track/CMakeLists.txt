target_sources(artseg_objects PRIVATE hand_track.cpp)
