candela_library(photometry
  SOURCES photometry.cpp
  PUBLIC_DEPS candela::spectral
)
