# scenes/drawing: a scene's snapshots and videos drawn by the renderer (render/), and collision mesh vertices read
# as the renderer reads them. It sees scene definitions, a model and poses, never the simulation.
add_library(robosandbox_scene_drawing STATIC scene_snapshots.cpp scene_video.cpp scene_plots.cpp)
add_library(robosandbox::scene_drawing ALIAS robosandbox_scene_drawing)
target_link_libraries(robosandbox_scene_drawing PUBLIC robosandbox::scene_schema robosandbox::render PRIVATE robosandbox::video robosandbox::plot)
robosandbox_warnings(robosandbox_scene_drawing)
# the glTF export (robosandbox gltf): the robot's visuals and a logged case's animation as one .glb
target_sources(robosandbox_scene_drawing PRIVATE gltf_export.cpp)
target_link_libraries(robosandbox_scene_drawing PRIVATE nlohmann_json::nlohmann_json)
