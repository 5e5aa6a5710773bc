# The Python module `pourpack`: the compiled extension _pourpack (pybind11)
# under a pure-Python package. In the build tree it is BUILD/python/pourpack/
# (PYTHONPATH=BUILD/python imports it); `cmake --install` puts it in the
# interpreter's dist-packages under the prefix.
if(NOT Python3_FOUND OR NOT Python3_Development_FOUND)
  message(FATAL_ERROR "POURPACK_PYTHON needs Python 3 with its headers (python3-dev); got Python3_FOUND=${Python3_FOUND}")
endif()

# The extension is a shared object: the static core is compiled as PIC
# (x86-64 code without FMA, so the numbers, and the packings, are the same).
set_target_properties(pourpack PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(_pourpack MODULE NO_EXTRAS pourpack_module.cpp)  # NO_EXTRAS: no LTO (its link warns)
target_link_libraries(_pourpack PRIVATE pourpack nlohmann_json::nlohmann_json)
set(POURPACK_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/pourpack)
set_target_properties(_pourpack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${POURPACK_PYTHON_PACKAGE_DIR})
configure_file(pourpack/__init__.py ${POURPACK_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
# For tests/CMakeLists.txt: what PYTHONPATH must hold.
set(POURPACK_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

set(POURPACK_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the package pourpack, relative to the prefix")
install(TARGETS _pourpack LIBRARY DESTINATION ${POURPACK_PYTHON_INSTALL_DIR}/pourpack)
install(FILES pourpack/__init__.py DESTINATION ${POURPACK_PYTHON_INSTALL_DIR}/pourpack)
