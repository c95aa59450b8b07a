  // Per-ray set-up of the ETF ray loop.
  etf_textureSize = vec3(textureSize(in_volume[0], 0));
  etf_voxelStep = 1.0 / etf_textureSize;
  etf_hasPrevious = false;
  etf_segmentLength = length(g_dirStep * etf_textureSize * in_cellSpacing[0]);
  etf_logSegmentLength = log(max(etf_segmentLength, 1e-30));
