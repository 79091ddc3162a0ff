plga_module(envs SOURCES layout.cpp env.cpp registry.cpp common.cpp pick.cpp place.cpp sweep.cpp demos.cpp DEPS plga::sim plga::config)
