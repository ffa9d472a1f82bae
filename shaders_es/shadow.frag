// Sun shadows' caster pass: only depth is written (the framebuffer has no colour target).
void main() {}
