candela_library(materials
  SOURCES hemisphere_sampling.cpp lambert.cpp mirror.cpp reflectance_check.cpp
  PUBLIC_DEPS candela::geometry candela::spectral glm::glm
)
