hexloom_add_layer(journal
  SOURCES src/aprepro.cpp src/tokens.cpp src/session.cpp src/commands_core.cpp src/commands_geometry.cpp
          src/commands_mesh.cpp src/commands_fe.cpp src/commands_edit.cpp src/commands_construct.cpp src/volume_mesh.cpp src/entity_lists.cpp
          src/commands_groups.cpp src/commands_tweak.cpp src/commands_composite.cpp src/commands_cuts.cpp
  DEPENDS hexloom::geom hexloom::mesh hexloom::surfmesh hexloom::weave hexloom::primal hexloom::volmesh hexloom::io)
