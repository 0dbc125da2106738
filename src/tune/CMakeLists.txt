# The tuner (snarc::tune): parameter space, constraints, robust objective, NLopt search.
find_package(NLopt REQUIRED)
add_library(snarc_tune STATIC space.cpp tune.cpp history.cpp spec.cpp)
add_library(snarc::tune ALIAS snarc_tune)
target_include_directories(snarc_tune PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(snarc_tune PUBLIC snarc::sim PRIVATE NLopt::nlopt)
snarc_set_warnings(snarc_tune)
