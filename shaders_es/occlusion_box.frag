// Occlusion test boxes write nothing: no outputs (so no type to mismatch the forward target
// or the G-buffer's integer targets) and colour writes off. The query counts the samples
// that pass the depth test.
void main() {}
