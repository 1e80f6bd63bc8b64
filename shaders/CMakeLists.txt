# shaders: filled in by the vk module work
