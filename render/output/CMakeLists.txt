# dusk_output: what a rendered frame becomes on disk (OpenColorIO display previews).
dusk_module(output SOURCES preview.cpp PUBLIC dusk_foundation PRIVATE OpenColorIO::OpenColorIO)
dusk_embed_files(TARGET dusk_output NAME embeddedOcio FILES config.ocio=${PROJECT_SOURCE_DIR}/configs/ocio/config.ocio)
