# the task families and scene sampling: every .cpp here (a new family is its files and a line in registry.cpp)
file(GLOB PLGA_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
plga_module(envs DIR ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${PLGA_ENVS_SOURCES} DEPS plga::sim plga::config)
