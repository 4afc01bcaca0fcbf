# mesen_ui: the operator console (a GLFW window, Dear ImGui's panels, the studio's pictures
# blitted in). Links mesen_render for the device and the targets it shows.
add_library(mesen_ui console.cpp console_panels.cpp)
target_include_directories(mesen_ui PUBLIC include)
target_link_libraries(mesen_ui PUBLIC mesen_render PRIVATE mesen_imgui_backends mesen_warnings)
