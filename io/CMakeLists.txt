hexloom_add_layer(io SOURCES src/exodus.cpp src/fe_model.cpp
  DEPENDS hexloom::mesh hexloom::geom PRIVATE_DEPENDS Exodus::exodus)
