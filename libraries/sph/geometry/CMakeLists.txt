# Pre-processing geometry: shapes, the particle lattice, and the region filler
# behind sphFill. VTK reads and measures STL surfaces; FiltersCore holds
# vtkImplicitPolyDataDistance, which the top-level component list lacks.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore)

add_library(sphGeometry SHARED
  BoxShape.cpp
  RotatedBoxShape.cpp
  PolygonShape.cpp
  CylinderShape.cpp
  StlShape.cpp
  ShapeFactory.cpp
  FillSpec.cpp
  SoilSpec.cpp
  RegionFiller.cpp
)
target_link_libraries(sphGeometry PUBLIC sphCore PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sphGeometry MODULES ${VTK_LIBRARIES})
