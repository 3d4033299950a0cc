-- Shared defaults of the sensor collator (proto thermal_slam.proto.CollatorOptions).

COLLATOR = {
  -- Per sensor: a queue longer than this is dispatched without waiting.
  max_queue_size = 1000,
  -- A silent sensor is waited for at most this much data time.
  max_lag_seconds = 1.,
}
