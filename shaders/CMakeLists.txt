# shaders: see ARCHITECTURE.md.
