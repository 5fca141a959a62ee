hexloom_add_layer(geom SOURCES src/model.cpp DEPENDS hexloom::core PRIVATE_DEPENDS hexloom_occt)
