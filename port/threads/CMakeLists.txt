# The thread pool for artseg_set_parallel_for: the standard library only, so
# that it builds beside the core in every tree (the tsan tree has no port layer).
find_package(Threads REQUIRED)
add_library(artseg_thread_pool STATIC thread_pool.cpp)
target_include_directories(artseg_thread_pool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(artseg_thread_pool PUBLIC artseg_static Threads::Threads)
artseg_set_warnings(artseg_thread_pool)
