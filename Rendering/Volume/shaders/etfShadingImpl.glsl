    // One ray sample: classify the segment from the previous sample to this
    // one (or this sample alone when point sampled) and composite front to back.
    // A sample that reads a non-finite voxel is transparent: neither it nor a
    // segment that starts or ends at it is composited.
    if (!g_skip)
    {
      vec3 etf_sampleGradient;
#ifdef ETF_DEFERRED_NORMAL
      etf_samplePosition = g_dataPos;
#endif
      vec2 etf_feature = etf_features(g_dataPos, etf_sampleGradient);
      bool etf_valid = etf_isFinite(etf_feature);
#ifdef ETF_BLOCK_LISTS
      // The cached block's list holds for this sample (and the segment to it)
      // only while the sample is inside that block: before the count-down,
      // at least one whole step is left. Otherwise (a segment that crosses
      // into the next block, or no block read yet) every drawn ETF.
#define ETF_LIST_ARGUMENT , (etf_blockStepsLeft >= 1.0 ? etf_blockList : etf_allList)
#else
#define ETF_LIST_ARGUMENT
#endif
#if ETF_MODE == 2
      if (etf_valid)
      {
        etf_compositeSample(etf_feature, etf_sampleGradient ETF_LIST_ARGUMENT);
      }
#else
      if (etf_hasPrevious && etf_valid)
      {
        etf_compositeSegment(etf_previousFeature, etf_feature,
          0.5 * (etf_previousGradient + etf_sampleGradient) ETF_LIST_ARGUMENT);
      }
      etf_previousFeature = etf_feature;
      etf_previousGradient = etf_sampleGradient;
#ifdef ETF_DEFERRED_NORMAL
      etf_previousPosition = g_dataPos;
#endif
      etf_hasPrevious = etf_valid;
#endif
#ifdef ETF_SKIPPING
      // The block flag is read only when the sample enters a new block (a
      // uniform array lookup per sample costs more than it saves on llvmpipe):
      // inside an active block the remaining whole steps are counted down.
      etf_blockStepsLeft -= 1.0;
      // A loop run at most once, not an if: llvmpipe runs an if's body for
      // every SIMD lane group (masked), but leaves a loop no lane enters.
      while (etf_blockStepsLeft < 0.0)
      {
        ivec3 etf_block = etf_blockOf(g_dataPos);
        float etf_steps = etf_stepsInsideBlock(g_dataPos, etf_block);
#ifdef ETF_BLOCK_LISTS
        // The list is the flag too: an inactive block's list is empty.
        etf_blockList = etf_readBlockList(etf_block);
        if ((etf_blockList.x | etf_blockList.y) != 0u)
#else
        if (etf_blockActive(etf_block))
#endif
        {
          etf_blockStepsLeft = etf_steps;
        }
        else
        {
          // Leap to the last sample inside this inactive block; the segments
          // jumped over lie inside it and carry less than the skipping bound.
          // The segment modes land one step short and let the next iteration
          // fetch the last sample's features as the new previous ones without
          // compositing (etf_hasPrevious = false): no feature fetch in this
          // branch, which llvmpipe would pay on every sample (masked SIMD).
#if ETF_MODE == 2
          float etf_leap = etf_steps;
#else
          float etf_leap = etf_steps - 1.0;
#endif
          etf_leap = min(etf_leap, max(floor(g_terminatePointMax - g_currentT) - 1.0, 0.0));
          if (etf_leap >= 1.0)
          {
            g_dataPos += etf_leap * g_dirStep;
            g_currentT += etf_leap;
            etf_hasPrevious = false;
          }
          etf_blockStepsLeft = 0.0;
        }
        break;
      }
#endif
    }
    else
    {
      etf_hasPrevious = false;
#ifdef ETF_SKIPPING
      etf_blockStepsLeft = -1.0;
#endif
    }
