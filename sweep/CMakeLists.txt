hexloom_add_layer(sweep
  SOURCES src/sweep.cpp
  DEPENDS hexloom::mesh hexloom::geom)
