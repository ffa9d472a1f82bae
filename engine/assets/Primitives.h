#pragma once
#include "MeshData.h"

namespace td::primitives {

// Generated shapes with outward normals, counter-clockwise front faces and UVs in [0,1].
MeshShape cube(float size = 1.0f);
MeshShape plane(float width, float depth, float uvRepeat = 1.0f);  // in XZ, facing +Y
MeshShape uvSphere(float radius, int segments, int rings);
MeshShape torus(float majorRadius, float minorRadius, int majorSegments, int minorSegments);
MeshShape cylinder(float radius, float height, int segments);  // capped, centred on the origin

MeshData single(MeshShape shape);  // wraps one shape as a model

}  // namespace td::primitives
