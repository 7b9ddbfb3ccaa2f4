# samples: see ARCHITECTURE.md.
