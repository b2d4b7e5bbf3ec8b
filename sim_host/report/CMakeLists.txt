# The flight and campaign report pages. The page's template (three.js and uPlot from
# node_modules, and page/*) is inlined at build time into one HTML file and a C++ source, so the
# executables carry it and the page works offline. Without node_modules (scripts/install-deps.sh
# not run) the build still succeeds; --report then says what is missing.
set(DC_NODE_MODULES ${PROJECT_SOURCE_DIR}/node_modules)
file(GLOB DC_PAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(DC_PAGE_LIBS ${DC_NODE_MODULES}/three/build/three.core.js ${DC_NODE_MODULES}/three/build/three.module.js
    ${DC_NODE_MODULES}/uplot/dist/uPlot.iife.min.js ${DC_NODE_MODULES}/uplot/dist/uPlot.min.css)
set(DC_PAGE_HTML ${CMAKE_CURRENT_BINARY_DIR}/report_template.html)
set(DC_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/report_page_template.cpp)
set(DC_REPORT_PAGE ON)
foreach(lib ${DC_PAGE_LIBS})
  if(NOT EXISTS ${lib})
    set(DC_REPORT_PAGE OFF)
  endif()
endforeach()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(DC_REPORT_PAGE)
  add_custom_command(OUTPUT ${DC_PAGE_HTML} ${DC_PAGE_CPP}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.py ${DC_NODE_MODULES}
            ${CMAKE_CURRENT_SOURCE_DIR}/page ${DC_PAGE_HTML} ${DC_PAGE_CPP}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.py ${DC_PAGE_SOURCES} ${DC_PAGE_LIBS}
    COMMENT "Inlining three.js, uPlot and the report page into its template")
else()
  message(STATUS "report: ${DC_NODE_MODULES} lacks three or uplot (scripts/install-deps.sh): no report page")
  file(WRITE ${DC_PAGE_CPP} "#include \"sim_host/report/page_template.hpp\"\nnamespace report {\nconst char* const kPageChunks[] = {\"\"};\nconst size_t kPageChunkCount = 0;\n}  // namespace report\n")
endif()

add_library(dc_report STATIC campaign_page.cpp csv_table.cpp flight_page.cpp page_template.cpp sitl_report.cpp ${DC_PAGE_CPP})
target_include_directories(dc_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dc_report PUBLIC dc_sitl_support dc_msg)
dc_host_target(dc_report)

add_executable(dronecourse-report report_main.cpp)
target_link_libraries(dronecourse-report PRIVATE dc_report)
dc_host_target(dronecourse-report)
set_target_properties(dronecourse-report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim_host)
