# The interactive editor: its own binary, so the headless dbugsim links no ImGui
# (`dbugsim edit` runs it).
add_library(editor STATIC editor.cpp script.cpp)
target_include_directories(editor PUBLIC .)
target_link_libraries(editor PUBLIC game engine_ui PkgConfig::IMGUI)

add_executable(dbugsim-editor main.cpp)
target_link_libraries(dbugsim-editor PRIVATE editor CLI11::CLI11)
