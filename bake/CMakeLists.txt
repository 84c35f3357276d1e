# The bake stage: its modules, and dusk_bake itself: a scene's bake section read into asset
# requests, their order, and the scheduler that bakes them into the store.
add_subdirectory(noise)
add_subdirectory(io)
add_subdirectory(gen)
add_subdirectory(store)
dusk_module(bake SOURCES scene.cpp scheduler.cpp PUBLIC dusk_gen dusk_store)
dusk_embed_files(TARGET dusk_bake NAME embeddedConfig FILES island.yaml=${PROJECT_SOURCE_DIR}/configs/island.yaml)
