hexloom_add_layer(geom
  SOURCES src/model.cpp src/registry.cpp src/evaluation.cpp src/primitives.cpp src/transforms.cpp
          src/booleans.cpp src/webcut.cpp src/exchange.cpp src/describe.cpp
          src/construct.cpp src/sweeps.cpp src/blends.cpp src/sheets.cpp src/cuts.cpp src/ids.cpp src/ids_sphere.cpp src/composite.cpp
  DEPENDS hexloom::core PRIVATE_DEPENDS hexloom_occt)
