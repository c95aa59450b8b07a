  // The partial last segment: the loop's last sample lies up to one step
  // before the box exit (the sample distance rarely divides the ray length);
  // integrate from it to the exit point with its true length, in every mode
  // (without it an ETF seen only near the exit loses up to one step).
  // Not after early termination (the exit is then farther than one step) nor
  // past the depth-buffer termination point.
#ifdef ETF_BLOCK_LISTS
#define ETF_LIST_ARGUMENT_ALL , etf_allList
#else
#define ETF_LIST_ARGUMENT_ALL
#endif
  if (!g_skip)
  {
    vec3 etf_last = g_dataPos - g_dirStep;
    float etf_fraction = min(etf_stepsToBoxExit(etf_last), g_terminatePointMax - g_currentT);
    if (etf_fraction > 1e-4 && etf_fraction <= 1.0)
    {
      vec3 etf_exit = clamp(etf_last + etf_fraction * g_dirStep, in_texMin[0], in_texMax[0]);
      float etf_fullLength = etf_segmentLength;
      etf_segmentLength = etf_fraction * etf_fullLength;
      etf_logSegmentLength = log(max(etf_segmentLength, 1e-30));
      vec3 etf_exitGradient;
      vec2 etf_exitFeature = etf_features(etf_exit, etf_exitGradient);
#ifdef ETF_DEFERRED_NORMAL
      etf_samplePosition = etf_exit; // the tail's far end for the deferred normal
#endif
#if ETF_MODE == 2
      // Right-endpoint rule, as for every other sample: the tail's weight at
      // its far end.
      if (etf_isFinite(etf_exitFeature))
      {
        etf_compositeSample(etf_exitFeature, etf_exitGradient ETF_LIST_ARGUMENT_ALL);
      }
#else
      if (etf_hasPrevious && etf_isFinite(etf_exitFeature))
      {
        etf_compositeSegment(etf_previousFeature, etf_exitFeature,
          0.5 * (etf_previousGradient + etf_exitGradient) ETF_LIST_ARGUMENT_ALL);
      }
#endif
      etf_segmentLength = etf_fullLength;
      etf_logSegmentLength = log(max(etf_fullLength, 1e-30));
    }
  }
//VTK::Shading::Exit
