# libcropcloud_ui: Qt 5 Widgets + VTK 9 (GUISupportQt). ui/sources.cmake lists the sources explicitly.
find_package(Qt5 REQUIRED COMPONENTS Widgets Concurrent Charts OpenGL Test)
set(CROPCLOUD_VTK_MODULES
    VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::FiltersSources VTK::FiltersCore
    VTK::FiltersGeneral VTK::GUISupportQt VTK::InteractionStyle VTK::InteractionWidgets VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType VTK::RenderingLOD VTK::RenderingLabel VTK::IOImage)
find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersSources FiltersCore FiltersGeneral GUISupportQt
    InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
    RenderingLOD RenderingLabel IOImage)
set(CROPCLOUD_VTK_MODULES ${CROPCLOUD_VTK_MODULES} PARENT_SCOPE)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(UI_SOURCES)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(cropcloud_ui STATIC ${UI_SOURCES})
target_include_directories(cropcloud_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cropcloud_ui PUBLIC cropcloud_core Qt5::Widgets Qt5::Concurrent Qt5::Charts
                                   ${CROPCLOUD_VTK_MODULES}
                                   PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(cropcloud_ui PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS cropcloud_ui MODULES ${CROPCLOUD_VTK_MODULES})
# Help > About and Help > User guide: the version and where the guide lies, set for the one file that needs them.
set_source_files_properties(actions/HelpActions.cpp PROPERTIES COMPILE_DEFINITIONS
    "CROPCLOUD_VERSION=\"${PROJECT_VERSION}\";CROPCLOUD_PCL_VERSION=\"${PCL_VERSION}\";CROPCLOUD_DOCS_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}/docs\";CROPCLOUD_DOCS_HTML_DIR=\"${CMAKE_BINARY_DIR}/packaging/doc-html\"")
