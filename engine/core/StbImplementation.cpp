// The single translation unit that instantiates the header-only image dependencies.
#define STB_IMAGE_IMPLEMENTATION
// Only the formats the engine reads (core/Image.h): stb_image's PNM, PSD, GIF, HDR and PIC
// readers are never asked for, and fuzz/image_fuzzer found the PNM one overflowing an int
// on a long width; left out, they are not there to attack.
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
