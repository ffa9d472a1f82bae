// Which G-buffer pixel an AO texel stands for. At full resolution, the pixel itself. At half
// resolution (TD_AO_HALF) texel q covers the 2x2 block from 2q and is computed on its top-left
// pixel, the one ao_upsample.frag weights it by: the upsample then knows exactly which surface
// each AO value belongs to.
ivec2 td_aoPixel(ivec2 q) {
#ifdef TD_AO_HALF
  return q * 2;
#else
  return q;
#endif
}
