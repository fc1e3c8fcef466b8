# The Python module: python/cmerl/ (pure Python) around _core (pybind11, cmerl_module.cc).
# The build tree's package is <build>/python/cmerl: PYTHONPATH=<build>/python.
# NO_EXTRAS: no link-time optimisation (the layers are not LTO objects) and no stripping.
pybind11_add_module(cmerl_python NO_EXTRAS cmerl_module.cc)
target_link_libraries(cmerl_python PRIVATE cmerl_pipelines)
set(CMERL_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/cmerl)
set_target_properties(cmerl_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMERL_PYTHON_PACKAGE})
file(GLOB CMERL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmerl/*.py)
foreach(source ${CMERL_PYTHON_SOURCES})
  get_filename_component(file ${source} NAME)
  configure_file(${source} ${CMERL_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

# Installed beside the system's packages for the prefix (Debian: <prefix>/lib/python3.11/
# dist-packages, on sys.path for /usr/local); elsewhere, PYTHONPATH.
set(CMERL_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the cmerl Python package, under the prefix")
install(TARGETS cmerl_python LIBRARY DESTINATION ${CMERL_PYTHON_INSTALL_DIR}/cmerl)
install(FILES ${CMERL_PYTHON_SOURCES} DESTINATION ${CMERL_PYTHON_INSTALL_DIR}/cmerl)
