"""The io layer: atomic files, run folders, MCAP writer and reader, the sweep database, versions."""
