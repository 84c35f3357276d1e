# dusk_store: the content-addressed asset cache (recipes and keys, manifests, lookup, bake on miss).
dusk_module(store SOURCES recipe.cpp store.cpp PUBLIC dusk_foundation PRIVATE PkgConfig::xxhash)
