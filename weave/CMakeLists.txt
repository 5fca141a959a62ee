hexloom_add_layer(weave
  SOURCES src/corner_marks.cpp src/loops.cpp src/stc_of.cpp src/sample_surfaces.cpp src/front.cpp
          src/weaver.cpp src/weaver_fallbacks.cpp src/weave.cpp src/diagram.cpp src/closure.cpp src/front_closure.cpp
  DEPENDS hexloom::mesh
  PRIVATE_DEPENDS PkgConfig::CAIRO)
