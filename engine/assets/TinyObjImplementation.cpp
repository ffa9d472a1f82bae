// The single translation unit that instantiates tinyobjloader (a header-only dependency).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
