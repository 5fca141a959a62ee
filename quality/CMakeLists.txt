hexloom_add_layer(quality SOURCES src/metrics.cpp DEPENDS hexloom::core)
