hexloom_add_layer(io SOURCES src/exodus.cpp src/fe_model.cpp src/element_types.cpp src/mid_nodes.cpp
  DEPENDS hexloom::mesh hexloom::geom PRIVATE_DEPENDS Exodus::exodus)
