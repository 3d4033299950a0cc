-- Shared defaults of the sensor setup (proto thermal_slam.proto.SensorSetupOptions).
-- A robot file includes this and overrides topics, extrinsics and intrinsics.

IDENTITY = {
  translation = { x = 0., y = 0., z = 0. },
  rotation = { x = 0., y = 0., z = 0., w = 1. },
}

SENSORS = {
  laser = {
    topic = "/scan",
    min_range = 0.1,
    max_range = 30.,
    -- Ranges that are the scanner's error codes, not distances (none here;
    -- carmen_flaser.lua lists the SICK LMS 2xx's): within half a millimetre.
    no_return_codes = {},
    no_return_code_tolerance = 0.0005,
  },
  imu = {
    topic = "/imu",
    laser_from_imu = IDENTITY,
  },
  odometry = {
    topic = "",
  },
  thermal_camera = {
    image_topic = "",
    camera_info_topic = "",
    laser_from_camera = IDENTITY,
    -- Seconds added to the image stamps (exposure = stamp + time_offset).
    time_offset = 0.,
    encoding = {
      -- 16UC1/mono16 as FLIR Lepton TLinear centikelvin, 32FC1 as degrees Celsius.
      kind = "FROM_IMAGE_ENCODING",
      linear_scale = 1.,
      linear_offset = 0.,
      planck_r1 = 0.,
      planck_r2 = 0.,
      planck_b = 0.,
      planck_f = 0.,
      planck_o = 0.,
      -- Concrete's (Barreira et al., Sensors 2021: 0.9-0.95), reflecting
      -- surroundings at room temperature.
      emissivity = 0.93,
      reflected_temperature_celsius = 20.,
    },
  },
  laser_height_above_floor = 0.,
  floor_to_ceiling_height = 0.,
}
