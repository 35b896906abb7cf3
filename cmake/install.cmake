# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules (included by the top-level CMakeLists.txt when FIV_INSTALL is on):
#   bin/fiv, lib/libfiv.a, lib/libfiv.so.MAJOR, include/fiv.h and include/fiv/*.h (the public headers;
#   the internal ones live in src/), lib/pkgconfig/fiv.pc, lib/cmake/fiv/ (find_package(fiv): fiv::fiv,
#   fiv::fiv_static, fiv::fiv_program), share/doc/fiv/*.md and, when there is one, the man page fiv(1).
#   RPATH for a prefix outside the system folders.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# RPATH: the installed program and libfiv.so find the libraries installed beside them, wherever the
# prefix is and wherever it is moved ($ORIGIN-relative, and the folders of dependencies outside the
# system's), unless the library folder is one the loader searches by itself. The system's folders: the
# loader's and the compiler's (with symbolic links resolved, as fiv_pc.cmake compares them).
set(FIV_SYSTEM_LIBDIRS "")
foreach(dir ${CMAKE_PLATFORM_IMPLICIT_LINK_DIRECTORIES} ${CMAKE_C_IMPLICIT_LINK_DIRECTORIES})
  get_filename_component(dir "${dir}" REALPATH)
  list(APPEND FIV_SYSTEM_LIBDIRS "${dir}")
endforeach()
get_filename_component(_fiv_libdir "${CMAKE_INSTALL_FULL_LIBDIR}" REALPATH)
if(NOT _fiv_libdir IN_LIST FIV_SYSTEM_LIBDIRS)
  file(RELATIVE_PATH _fiv_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  if(NOT FIV_PROGRAM_STATIC) # a static program has no dynamic section to hold one
    set_target_properties(fiv PROPERTIES INSTALL_RPATH "$ORIGIN/${_fiv_bin_to_lib}" INSTALL_RPATH_USE_LINK_PATH ON)
  endif()
  set_target_properties(fivshared PROPERTIES INSTALL_RPATH "$ORIGIN" INSTALL_RPATH_USE_LINK_PATH ON)
endif()

install(TARGETS fivlib fivshared fiv EXPORT fivTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/fiv/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fiv)

# The CMake package.
set(FIV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fiv)
install(EXPORT fivTargets NAMESPACE fiv:: DESTINATION ${FIV_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fivConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fivConfig.cmake INSTALL_DESTINATION ${FIV_CMAKE_DIR})
# 0.x: the SONAME's major version is the promise (libfiv.so.0); a new major version breaks it.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fivConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fivConfig.cmake ${PROJECT_BINARY_DIR}/fivConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/fivDependencies.cmake
        DESTINATION ${FIV_CMAKE_DIR})

# fiv.pc. The dependencies with a pkg-config file of their own go to Requires.private, the others
# (Debian's MPC has none) to Libs.private with OpenMP's flags: `pkg-config --static --libs fiv` is all
# a static link needs (fiv_perturb_run uses OpenMP).
find_package(PkgConfig QUIET)
set(FIV_PC_REQUIRES_PRIVATE "")
set(FIV_PC_LIBS_PRIVATE "-lmpc")
foreach(dep mpfr gmp gsl)
  set(_have FALSE)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(FIV_PC_${dep} QUIET ${dep})
    set(_have ${FIV_PC_${dep}_FOUND})
  endif()
  if(_have)
    string(APPEND FIV_PC_REQUIRES_PRIVATE " ${dep}")
  elseif(dep STREQUAL "gsl")
    string(APPEND FIV_PC_LIBS_PRIVATE " -lgsl -lgslcblas")
  else()
    string(APPEND FIV_PC_LIBS_PRIVATE " -l${dep}")
  endif()
endforeach()
string(STRIP "${FIV_PC_REQUIRES_PRIVATE}" FIV_PC_REQUIRES_PRIVATE)
string(APPEND FIV_PC_LIBS_PRIVATE " -lm")
if(OpenMP_C_FOUND)
  string(APPEND FIV_PC_LIBS_PRIVATE " ${OpenMP_C_FLAGS}")
endif()
# prefix relative to the .pc file (its folder is LIBDIR/pkgconfig), or absolute when LIBDIR is.
set(FIV_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(FIV_PC_TO_PREFIX "") # unused below
  set(FIV_PC_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR})
  set(FIV_PC_INCLUDEDIR ${CMAKE_INSTALL_FULL_INCLUDEDIR})
else()
  string(REGEX REPLACE "[^/]+" ".." FIV_PC_TO_PREFIX "${FIV_PC_DIR}")
  set(FIV_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(FIV_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
# Libs' -Wl,-rpath is decided at install time, for the prefix installed to (cmake/fiv_pc.cmake):
# @FIV_PC_RPATH@ is kept for it here.
set(FIV_PC_RPATH "@FIV_PC_RPATH@")
configure_file(${PROJECT_SOURCE_DIR}/cmake/fiv.pc.in ${PROJECT_BINARY_DIR}/fiv.pc.in @ONLY)
install(CODE "set(FIV_PC_IN \"${PROJECT_BINARY_DIR}/fiv.pc.in\")
  set(FIV_PC_OUT \"${PROJECT_BINARY_DIR}/fiv.pc\")
  set(FIV_PC_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(FIV_SYSTEM_LIBDIRS \"${FIV_SYSTEM_LIBDIRS}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/fiv_pc.cmake\")")
install(FILES ${PROJECT_BINARY_DIR}/fiv.pc DESTINATION ${FIV_PC_DIR})

# The man page fiv(1): doc/fiv.1 when it is in the tree, else FIV_MAN_PAGE (a generator, such as
# help2man run on the built program, writes it there; OPTIONAL: installed when it exists at install time).
set(FIV_MAN_PAGE ${PROJECT_BINARY_DIR}/doc/fiv.1 CACHE FILEPATH "The man page fiv(1) to install, when it exists")
if(EXISTS ${PROJECT_SOURCE_DIR}/doc/fiv.1)
  set(FIV_MAN_PAGE ${PROJECT_SOURCE_DIR}/doc/fiv.1)
endif()
install(FILES ${FIV_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
# The documentation, doc/*.md, in share/doc/fiv (fiv(1)'s SEE ALSO points there).
file(GLOB FIV_DOC_PAGES ${PROJECT_SOURCE_DIR}/doc/*.md)
install(FILES ${FIV_DOC_PAGES} DESTINATION ${CMAKE_INSTALL_DOCDIR})
