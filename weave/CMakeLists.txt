hexloom_add_layer(weave
  SOURCES src/corner_marks.cpp src/loops.cpp src/stc_of.cpp src/sample_surfaces.cpp src/front.cpp
          src/weaver.cpp src/weaver_fallbacks.cpp src/weave.cpp src/diagram.cpp
  DEPENDS hexloom::mesh
  PRIVATE_DEPENDS PkgConfig::CAIRO)
