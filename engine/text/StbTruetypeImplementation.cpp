// The single translation unit that instantiates stb_truetype (glyph rasterisation for text).
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
