hexloom_add_layer(core SOURCES src/error.cpp src/log.cpp DEPENDS fmt::fmt)
