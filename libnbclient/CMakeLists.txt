# libnbclient: see ARCHITECTURE.md.
