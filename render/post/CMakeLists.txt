# dusk_post: the post-process stack and its effects.
dusk_module(post SOURCES stack.cpp PUBLIC dusk_gl)
