# The Python module, built with Debian's pybind11 for Debian's /usr/bin/python3 and installed
# where that interpreter looks (/usr/local/lib/python3.X/dist-packages).
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the salto module")
find_package(Python 3 COMPONENTS Interpreter Development REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (GCC warns about its serial LTRANS jobs)
pybind11_add_module(_salto NO_EXTRAS module.cpp theory.cpp design.cpp)
# yaml-cpp reads the canonical dive for Dive.to_dict
target_link_libraries(_salto PRIVATE salto::salto yaml-cpp)
# the build tree holds an importable package: build/python/salto/
set_target_properties(_salto PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/salto)
set(SALTO_PY_SOURCES salto/__init__.py salto/plot.py)
foreach(f ${SALTO_PY_SOURCES})
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE SALTO_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS _salto LIBRARY DESTINATION ${SALTO_PYTHON_SITE}/salto)
install(FILES ${SALTO_PY_SOURCES} DESTINATION ${SALTO_PYTHON_SITE}/salto)

if(SALTO_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SALTO_SOURCE_DIR=${PROJECT_SOURCE_DIR};SALTO_CLI=$<TARGET_FILE:salto_cli>")
endif()
