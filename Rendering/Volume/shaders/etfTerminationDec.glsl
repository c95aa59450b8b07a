// Early ray termination once the accumulated opacity exceeds 1 - 1/1024: the
// rest of the ray can add at most 1/1024 to any channel.
const float g_opacityThreshold = 1.0 - 1.0 / 1024.0;
