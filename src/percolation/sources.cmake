# Percolation on the contact network (Newman-Ziff, clusters, fractal dimension).
set(POURPACK_PERCOLATION_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/newman_ziff.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fractal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/network.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_network.cpp
)
