# core library and CLI: filled in by the simulation core
