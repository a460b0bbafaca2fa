# FindSuiteSparseParts.cmake — the parts of SuiteSparse that stance uses, as Debian
# (SuiteSparse 5.12, headers in /usr/include/suitesparse) installs them; that
# release ships no CMake package of its own.
#
# Imported targets (each only when found):
#   SuiteSparse::suitesparseconfig  SuiteSparse::amd  SuiteSparse::camd  SuiteSparse::ldl
#   SuiteSparse::cholmod
# Result variables: SuiteSparseParts_FOUND, SuiteSparseParts_INCLUDE_DIR,
#   SuiteSparseParts_<part>_FOUND, SuiteSparseParts_<part>_LIBRARY.
# find_package(SuiteSparseParts COMPONENTS ldl amd) makes those parts required;
# without COMPONENTS, ldl, amd and suitesparseconfig are required, camd and cholmod optional.

find_path(SuiteSparseParts_INCLUDE_DIR NAMES SuiteSparse_config.h
  PATH_SUFFIXES suitesparse)

set(_ssp_all suitesparseconfig amd camd ldl cholmod)
# Header and link dependencies of each part, in link order.
set(_ssp_header_suitesparseconfig SuiteSparse_config.h)
set(_ssp_header_amd amd.h)
set(_ssp_header_camd camd.h)
set(_ssp_header_ldl ldl.h)
set(_ssp_header_cholmod cholmod.h)
set(_ssp_deps_suitesparseconfig "")
set(_ssp_deps_amd suitesparseconfig)
set(_ssp_deps_camd suitesparseconfig)
set(_ssp_deps_ldl suitesparseconfig)
set(_ssp_deps_cholmod amd suitesparseconfig)

if(NOT SuiteSparseParts_FIND_COMPONENTS)
  set(SuiteSparseParts_FIND_COMPONENTS ldl amd suitesparseconfig camd cholmod)
  set(SuiteSparseParts_FIND_REQUIRED_ldl TRUE)
  set(SuiteSparseParts_FIND_REQUIRED_amd TRUE)
  set(SuiteSparseParts_FIND_REQUIRED_suitesparseconfig TRUE)
endif()

foreach(_part IN LISTS _ssp_all)
  find_library(SuiteSparseParts_${_part}_LIBRARY NAMES ${_part})
  set(SuiteSparseParts_${_part}_FOUND FALSE)
  if(SuiteSparseParts_INCLUDE_DIR AND SuiteSparseParts_${_part}_LIBRARY
     AND EXISTS "${SuiteSparseParts_INCLUDE_DIR}/${_ssp_header_${_part}}")
    set(SuiteSparseParts_${_part}_FOUND TRUE)
  endif()
  mark_as_advanced(SuiteSparseParts_${_part}_LIBRARY)
endforeach()
mark_as_advanced(SuiteSparseParts_INCLUDE_DIR)

if(SuiteSparseParts_INCLUDE_DIR AND EXISTS "${SuiteSparseParts_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${SuiteSparseParts_INCLUDE_DIR}/SuiteSparse_config.h" _ssp_version_lines
    REGEX "^#define SUITESPARSE_(MAIN|SUB|SUBSUB)_VERSION[ \t]+[0-9]+")
  foreach(_field MAIN SUB SUBSUB)
    string(REGEX REPLACE ".*SUITESPARSE_${_field}_VERSION[ \t]+([0-9]+).*" "\\1"
      _ssp_${_field} "${_ssp_version_lines}")
  endforeach()
  set(SuiteSparseParts_VERSION "${_ssp_MAIN}.${_ssp_SUB}.${_ssp_SUBSUB}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseParts
  REQUIRED_VARS SuiteSparseParts_INCLUDE_DIR
  VERSION_VAR SuiteSparseParts_VERSION
  HANDLE_COMPONENTS)

if(SuiteSparseParts_FOUND)
  foreach(_part IN LISTS _ssp_all)
    if(SuiteSparseParts_${_part}_FOUND AND NOT TARGET SuiteSparse::${_part})
      add_library(SuiteSparse::${_part} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_part} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparseParts_${_part}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparseParts_INCLUDE_DIR}")
      set(_ssp_links "")
      foreach(_dep IN LISTS _ssp_deps_${_part})
        if(TARGET SuiteSparse::${_dep})
          list(APPEND _ssp_links SuiteSparse::${_dep})
        endif()
      endforeach()
      if(_ssp_links)
        set_target_properties(SuiteSparse::${_part} PROPERTIES
          INTERFACE_LINK_LIBRARIES "${_ssp_links}")
      endif()
    endif()
  endforeach()
endif()
