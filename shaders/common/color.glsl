// Colour helpers shared by dusk's shaders. Colours are scene-linear Rec.709.
float luminance(vec3 rgb) { return dot(rgb, vec3(0.2126, 0.7152, 0.0722)); }
