hexloom_add_layer(mesh SOURCES src/quad_mesh.cpp src/hex_mesh.cpp src/model_mesh.cpp DEPENDS hexloom::core)
