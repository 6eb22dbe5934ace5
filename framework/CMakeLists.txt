iac_library(iac_framework framework)
target_link_libraries(iac_framework PUBLIC Eigen3::Eigen Boost::headers Threads::Threads)
