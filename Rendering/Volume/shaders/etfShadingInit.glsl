  // Per-ray set-up of the ETF ray loop. Sample n lies at etf_rayStart + n
  // g_dirStep (see etfShadingImpl.glsl).
  etf_rayStart = g_dataPos;
  etf_rayStartT = g_currentT;
  etf_textureSize = vec3(textureSize(in_volume[0], 0));
  etf_voxelStep = 1.0 / etf_textureSize;
  etf_segmentLength = length(g_dirStep * etf_textureSize * in_cellSpacing[0]);
  etf_logSegmentLength = log(max(etf_segmentLength, 1e-30));
  // The first sample lies g_rayJitter inside the box: start the first segment
  // at the entry point itself, so that segments cover the ray from the entry
  // (as point sampling's D-weighted samples do) instead of losing one step.
  etf_previousFeature = etf_features(
    clamp(g_dataPos - g_rayJitter, in_texMin[0], in_texMax[0]), etf_previousGradient);
#ifdef ETF_DEFERRED_NORMAL
  etf_previousPosition = clamp(g_dataPos - g_rayJitter, in_texMin[0], in_texMax[0]);
#endif
  etf_hasPrevious = etf_isFinite(etf_previousFeature);
#ifdef ETF_SKIPPING
  etf_blockStepsLeft = -1.0;
  etf_skippedDepth = 0.0;
  etf_pendingLeap = false;
  etf_chainSegments = all(lessThanEqual(abs(g_dirStep) * etf_textureSize, vec3(1.0)));
#endif
#ifdef ETF_BLOCK_LISTS
  // Bits 0 .. etf_count - 1: every drawn ETF.
  etf_allList = uvec2(etf_count >= 32 ? 0xffffffffu : (1u << uint(etf_count)) - 1u,
    etf_count >= 64 ? 0xffffffffu
                    : (etf_count <= 32 ? 0u : (1u << uint(etf_count - 32)) - 1u));
  etf_blockList = etf_allList;
#endif
#ifdef ETF_SHADE
  // View and halfway vectors of this ray (VTK's computeRayDirection(), dataset space).
  etf_initLighting(computeRayDirection());
  etf_unshadedBudget = ETF_UNSHADED_BUDGET;
#endif
