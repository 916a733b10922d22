find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

add_executable(sweepwatch sweepwatch.cpp demo.cpp)
target_compile_definitions(sweepwatch PRIVATE SWEEPWATCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(sweepwatch PRIVATE sweepwatch::core sweepwatch::viewer CLI11::CLI11 spdlog::spdlog sweepwatch_warnings)
install(TARGETS sweepwatch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
