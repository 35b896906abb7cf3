# SPDX-License-Identifier: GPL-3.0-or-later
# fiv.pc written when installing (run by cmake/install.cmake's install(CODE)), since the prefix is known
# only then (`cmake --install --prefix P` may differ from the configured one): its Libs get
# -Wl,-rpath,${libdir} when the library folder is not one the loader searches by itself, so that a
# program built with `pkg-config --libs fiv` against such a prefix runs without LD_LIBRARY_PATH.
# In: FIV_PC_IN (fiv.pc configured with @FIV_PC_RPATH@ left in), FIV_PC_OUT, FIV_PC_LIBDIR (the library
# folder, absolute or relative to CMAKE_INSTALL_PREFIX), FIV_SYSTEM_LIBDIRS (the loader's and the
# compiler's own library folders).
if(IS_ABSOLUTE "${FIV_PC_LIBDIR}")
  set(_libdir "${FIV_PC_LIBDIR}")
else()
  set(_libdir "${CMAKE_INSTALL_PREFIX}/${FIV_PC_LIBDIR}")
endif()
get_filename_component(_libdir "${_libdir}" REALPATH)
set(FIV_PC_RPATH "")
list(FIND FIV_SYSTEM_LIBDIRS "${_libdir}" _system)
if(_system EQUAL -1)
  set(FIV_PC_RPATH " -Wl,-rpath,\${libdir}")
endif()
configure_file("${FIV_PC_IN}" "${FIV_PC_OUT}" @ONLY)
