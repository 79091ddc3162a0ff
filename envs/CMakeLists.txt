plga_module(envs SOURCES layout.cpp env.cpp pick.cpp demos.cpp DEPS plga::sim plga::config)
