# viewer: see ARCHITECTURE.md.
