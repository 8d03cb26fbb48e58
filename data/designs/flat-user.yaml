# The flat design (flat.yaml) given as a user geometry: flat-user.geo is the cross-section that
# `wmbp mesh ../cases/pump/flat-default.yaml -o OUT` writes as OUT/cross-section.geo, in metres, with
# the physical groups of a user geometry (README.md, "User geometry"). Edit a copy of it to make a
# pump of your own; a .msh (OUT/cross-section.msh, or gmsh's own) brings its meshes as they are.
description: flat design A as a gmsh geometry (the template written by wmbp mesh)
geometry: flat-user.geo
