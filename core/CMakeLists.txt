hexloom_add_layer(core SOURCES src/error.cpp src/log.cpp src/parallel.cpp src/phases.cpp DEPENDS fmt::fmt PRIVATE_DEPENDS TBB::tbb)
