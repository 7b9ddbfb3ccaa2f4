# operators: see ARCHITECTURE.md.
