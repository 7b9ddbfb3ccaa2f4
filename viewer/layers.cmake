# The viewer's layers, bottom up, and the folders each may include (besides itself).
# Read by tests/viewer/check_layers.cmake; keep in step with viewer/CMakeLists.txt and
# ARCHITECTURE.md.
set(NUBUCK_VIEWER_LAYERS world net core web render video input scene tools headless ui app)
set(NUBUCK_VIEWER_ALLOWED_world "")
set(NUBUCK_VIEWER_ALLOWED_net world)
set(NUBUCK_VIEWER_ALLOWED_core world net)
set(NUBUCK_VIEWER_ALLOWED_web world net core)
set(NUBUCK_VIEWER_ALLOWED_render "")
set(NUBUCK_VIEWER_ALLOWED_video render)
set(NUBUCK_VIEWER_ALLOWED_input "")
set(NUBUCK_VIEWER_ALLOWED_scene world core render input)
set(NUBUCK_VIEWER_ALLOWED_tools world core input)
set(NUBUCK_VIEWER_ALLOWED_headless world core render video input scene)
set(NUBUCK_VIEWER_ALLOWED_ui world core render video input scene tools headless)
# GL declarations (libepoxy, <GL/...>, <GLES...>) stay inside render/'s sources: the render
# headers hand GL names around as GlName (render/gl_name.h), so whoever fills a RenderScene
# compiles and tests without GL. No header includes GL except these, which only render/'s .cpp
# files include.
set(NUBUCK_VIEWER_GL_HEADERS render/gl_read_back.h)
set(NUBUCK_VIEWER_ALLOWED_app world net core web render video input scene tools headless ui)
