# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module fiv (import fiv), a C extension on the CPython and NumPy C APIs over libfiv's plain-data
# entry points (fiv/plain.h). Built when a Python 3 with its development headers and NumPy is found
# (Debian: python3-dev, python3-numpy), into build/python (PYTHONPATH=build/python python3 -c 'import fiv');
# installed into PREFIX/FIV_PYTHON_SITEARCH. The interpreter: Python3_EXECUTABLE when given, else the first
# python3 that imports numpy (the one on PATH, then /usr/bin/python3).
if(NOT DEFINED Python3_EXECUTABLE)
  foreach(candidate python3 /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy, sys; print(sys.executable)" RESULT_VARIABLE rc
                    OUTPUT_VARIABLE exe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(rc EQUAL 0 AND exe)
      set(Python3_EXECUTABLE ${exe} CACHE FILEPATH "The Python the fiv module is built for (one with NumPy)")
      break()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT (Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND AND Python3_NumPy_FOUND))
  message(STATUS "fiv: the Python module is not built (it needs python3-dev and python3-numpy)")
  add_custom_target(fiv_python COMMAND ${CMAKE_COMMAND} -E echo
                    "fiv: the Python module is not built (install python3-dev and python3-numpy, then reconfigure)" VERBATIM)
  set(FIV_WITH_PYTHON OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "fiv: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}, NumPy ${Python3_NumPy_VERSION})")
set(FIV_WITH_PYTHON ON PARENT_SCOPE)
set(FIV_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

file(GLOB FIV_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
Python3_add_library(fiv_python MODULE WITH_SOABI ${FIV_PYTHON_SOURCES})
set_target_properties(fiv_python PROPERTIES OUTPUT_NAME fiv LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# libfiv.a is position-independent: the module carries the library and needs no libfiv.so at run time
target_link_libraries(fiv_python PRIVATE fivlib Python3::NumPy Threads::Threads)
# where the NumPy it is built against lives: the module adds it to sys.path when the importing
# interpreter (another python3 of the same version) cannot import numpy itself
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, os; print(os.path.dirname(os.path.dirname(numpy.__file__)))"
                OUTPUT_VARIABLE FIV_NUMPY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
target_compile_definitions(fiv_python PRIVATE FIV_NUMPY_SITE="${FIV_NUMPY_SITE}")

if(FIV_INSTALL)
  if(NOT FIV_PYTHON_SITEARCH) # lib/python3.X/site-packages: the interpreter's own layout, under any prefix
    execute_process(COMMAND ${Python3_EXECUTABLE} -c
                    "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/P', 'base': '/P'}), '/P'))"
                    OUTPUT_VARIABLE sitearch OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(FIV_PYTHON_SITEARCH ${sitearch} CACHE STRING "Where under the prefix the Python module is installed" FORCE)
  endif()
  install(TARGETS fiv_python LIBRARY DESTINATION ${FIV_PYTHON_SITEARCH})
endif()
