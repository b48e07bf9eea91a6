# cmake --install: libraries, headers, tools, maps, the CMake package and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(NBV_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/nbv_explore)
set(NBV_INSTALL_MAPS_DIR ${CMAKE_INSTALL_DATADIR}/nbv_explore/maps)

install(TARGETS ${NBV_CORE_LAYERS} nbv_ompl_plugins nbv_session EXPORT nbv_exploreTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS nbv_explore nbv_benchmark nbv_reference_route RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/nbv ompl_plugins/include/nbv_ompl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/include/nbv/Version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nbv)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(DIRECTORY maps/ DESTINATION ${NBV_INSTALL_MAPS_DIR})
install(PROGRAMS scripts/report.py DESTINATION ${CMAKE_INSTALL_DATADIR}/nbv_explore/scripts)
install(FILES scripts/trial_stats.py DESTINATION ${CMAKE_INSTALL_DATADIR}/nbv_explore/scripts)
# The team tables and the soak check, for a user's own team sweeps (docs/teams.md).
install(PROGRAMS benchmarks/python/team_table.py benchmarks/python/soak_check.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/nbv_explore/scripts)
install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
# The benchmarks' manual (the log format, shards, resuming), which the README and the guides point to.
install(FILES benchmarks/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/benchmarks)
# The results' READMEs and tables (0.5 MB of Markdown; not their logs and databases), their text records and the
# scripts that made them, which the manual and the figures of the docs name.
install(DIRECTORY benchmarks/results/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/benchmarks/results FILES_MATCHING
        PATTERN "*.md" PATTERN "*.txt" PATTERN "*.sh")

install(EXPORT nbv_exploreTargets NAMESPACE nbv_explore:: DESTINATION ${NBV_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/nbv_exploreConfig.cmake.in ${CMAKE_BINARY_DIR}/nbv_exploreConfig.cmake
                              INSTALL_DESTINATION ${NBV_INSTALL_CMAKE_DIR} PATH_VARS NBV_INSTALL_MAPS_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/nbv_exploreConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/nbv_exploreConfig.cmake ${CMAKE_BINARY_DIR}/nbv_exploreConfigVersion.cmake
        DESTINATION ${NBV_INSTALL_CMAKE_DIR})

# The pkg-config file finds the prefix from its own place, so that the package works wherever it is installed.
file(RELATIVE_PATH NBV_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" NBV_PC_TO_PREFIX "${NBV_PC_TO_PREFIX}")
configure_file(cmake/nbv_explore.pc.in ${CMAKE_BINARY_DIR}/nbv_explore.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/nbv_explore.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
