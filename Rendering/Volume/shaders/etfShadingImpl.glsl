    // One ray sample: classify the segment from the previous sample to this
    // one (or this sample alone when point sampled) and composite front to back.
    // A sample that reads a non-finite voxel is transparent: neither it nor a
    // segment that starts or ends at it is composited.
    // Sample n lies at the ray start + n steps, computed from n, not
    // accumulated: VTK's loop adds g_dirStep once per sample, and a leap adds
    // many steps at once, which rounds differently. llvmpipe quantises the
    // texel weights (8 bits for 8-bit textures), so a ~1e-5 texture
    // coordinate difference can change a fetch, and on a sharp ETF over a
    // steep edge that changed pixels by up to 0.41 between skipping on and
    // off. With the position a function of n only, a leap lands exactly
    // where the samples without skipping lie.
    g_dataPos = etf_rayStart + (g_currentT - etf_rayStartT) * g_dirStep;
    if (!g_skip)
    {
#ifdef ETF_SKIPPING
      // A pending leap: the last iteration leapt a block, so this one looks at
      // the next block before it fetches anything, and leaps it too when the
      // ray can afford it: a run of leapt blocks then costs one iteration
      // with no feature fetch per block, not two samples per block (with one
      // block per two iterations, a frame with every block leapt took 0.26x
      // of the unskipped frame). Point sampling: the leap removes the
      // current sample n and the samples after it inside its block Y, n ..
      // n + k. Segments: the current sample n ends the last removed segment;
      // the leap removes the segments ending at n + 1 .. n + 1 + k (p_{n+1}
      // .. p_{n+1+k} inside Y), the first of which starts at p_n, one step
      // before Y: within the voxel around Y that Y's box covers too (see
      // vtkEllipsoidalGaussianVolumeBlocks), given steps of at most one
      // voxel per axis (etf_chainSegments, the condition for a pending leap
      // in these modes); a segment's features, interpolated linearly between
      // its ends, stay in that box, which is convex. So kappa_b bounds the
      // extinction along all k + 1 removed samples or segments. Each leap
      // leaves a later iteration to come: a sample to process (point) or to
      // fetch as the new previous one (segments).
      bool etf_fetch = true;
      while (etf_pendingLeap) // a loop run at most once (see below)
      {
        etf_pendingLeap = false;
#if ETF_MODE == 2
        vec3 etf_next = g_dataPos;
        float etf_last = floor(g_terminatePointMax - g_currentT) - 1.0;
#else
        vec3 etf_next = etf_rayStart + (g_currentT + 1.0 - etf_rayStartT) * g_dirStep;
        float etf_last = floor(g_terminatePointMax - g_currentT) - 2.0;
#endif
        ivec3 etf_nextBlock = etf_blockOf(etf_next);
        float etf_k = min(etf_stepsInsideBlock(etf_next, etf_nextBlock), etf_last);
        float etf_nextCharge = (1.0 - g_fragColor.a) *
          etf_readBlockExtinction(etf_nextBlock).x * (etf_k + 1.0) * etf_segmentLength;
        if (etf_k >= 0.0 && etf_skippedDepth + etf_nextCharge <= ETF_SKIPPING_BUDGET)
        {
          etf_skippedDepth += etf_nextCharge;
          g_currentT += etf_k;
          g_dataPos = etf_rayStart + (g_currentT - etf_rayStartT) * g_dirStep;
          etf_pendingLeap = true;
          etf_fetch = false;
        }
        break;
      }
      // The sample itself (a loop run at most once: lanes with a pending
      // leap skip it).
      while (etf_fetch)
      {
#endif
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
      // The block's bound is read only when the sample enters a new block (a
      // read per sample costs more than it saves on llvmpipe): inside a
      // block the ray does not leap, the remaining whole steps are counted down.
      etf_blockStepsLeft -= 1.0;
      // A loop run at most once, not an if: llvmpipe runs an if's body for
      // every SIMD lane group (masked), but leaves a loop no lane enters.
      while (etf_blockStepsLeft < 0.0)
      {
        ivec3 etf_block = etf_blockOf(g_dataPos);
        float etf_steps = etf_stepsInsideBlock(g_dataPos, etf_block);
        vec2 etf_kappa = etf_readBlockExtinction(etf_block);
        // A leap of L steps from sample i removes, in point sampling, the
        // samples i+1 .. i+L (each of weight one step length); in the
        // segment modes it lands one step short and lets the next iteration
        // fetch the landing sample's features as the new previous ones
        // without compositing (etf_hasPrevious = false: no feature fetch in
        // this branch, which llvmpipe would pay on every sample), so it
        // removes the L + 1 segments from i to i+L+1. Either way every
        // removed sample or segment lies inside this block (i+L+1 <= i+steps
        // in the segment modes), where the extinction is at most kappa_b:
        // the optical depth removed is at most kappa_b * removed steps *
        // step length. It lies behind what the ray has composited: removing
        // depth d where the transmittance is T changes the pixel by at most
        // T d (and the transmittance here is what is left of alpha in this,
        // the skipped, ray; removals in front of a sample only raise it), so
        // the charge is T kappa_b * length: behind an opaque surface the
        // air costs almost nothing.
#if ETF_MODE == 2
        float etf_leap = etf_steps;
#else
        float etf_leap = etf_steps - 1.0;
#endif
        etf_leap = min(etf_leap, max(floor(g_terminatePointMax - g_currentT) - 1.0, 0.0));
#if ETF_MODE == 2
        float etf_removed = etf_leap;
#else
        float etf_removed = etf_leap + 1.0;
#endif
        float etf_transmittance = 1.0 - g_fragColor.a;
        float etf_charge = etf_transmittance * etf_kappa.x * etf_removed * etf_segmentLength;
        if (etf_leap >= 1.0 && etf_skippedDepth + etf_charge <= ETF_SKIPPING_BUDGET)
        {
          etf_skippedDepth += etf_charge;
          g_dataPos += etf_leap * g_dirStep; // the next sample's position is recomputed from g_currentT
          g_currentT += etf_leap;
          etf_hasPrevious = false;
          etf_blockStepsLeft = 0.0;
#if ETF_MODE == 2
          etf_pendingLeap = true;
#else
          etf_pendingLeap = etf_chainSegments;
#endif
        }
        else
        {
          etf_blockStepsLeft = etf_steps;
#ifdef ETF_BLOCK_LISTS
          // The list holds for the samples i+1 .. i+steps (point) or the
          // segments ending there: steps step lengths inside this block, over
          // which the list drops at most etf_kappa.y of extinction. Charged
          // like a leap; a list the ray cannot afford is replaced by every
          // drawn ETF.
          // (The transmittance at the block entry is at least the one at
          // each of those samples.)
          float etf_listCharge = etf_transmittance * etf_kappa.y * etf_steps * etf_segmentLength;
          bool etf_useList = etf_skippedDepth + etf_listCharge <= ETF_SKIPPING_BUDGET;
          etf_skippedDepth += etf_useList ? etf_listCharge : 0.0;
          etf_blockList = etf_useList ? etf_readBlockList(etf_block) : etf_allList;
#endif
        }
        break;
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
      etf_pendingLeap = false;
#endif
    }
