-- Defaults of the curing analytics and report (proto thermal_slam.proto.CuringOptions).
-- A site file includes this, sets `curing = CURING` and overrides what it knows
-- (pour times, the mix's strength calibration, the required strength).

CURING = {
  interpolation = {
    method = "LINEAR",
    -- Before a point's first sample: a straight line from the fresh concrete
    -- temperature at the pour (set it from the delivery tickets). This neither
    -- invents the hydration peak nor holds a later, warmer reading back to the
    -- pour, so the early maturity errs low (the safe side for formwork removal).
    before_first_sample = "RAMP_FROM_PLACEMENT_TEMPERATURE",
    placement_temperature = 20.,
    -- Daily sessions are normal; a missed day (or more) is flagged.
    max_gap_hours = 30.,
    -- ASTM C1074 sums over recording intervals of at most 0.5 h early on.
    integration_step_hours = 0.25,
  },
  maturity = {
    -- ASTM C1074: T0 = -10 degC for ordinary Portland cement without admixtures.
    datum_temperature = -10.,
    reference_temperature = 20.,
    -- 33.5 kJ/mol, Freiesleben Hansen & Pedersen (1977), in J/mol.
    activation_energy = 33500.,
    use_freiesleben_hansen_pedersen = false,
    fhp_threshold_temperature = 20.,
    -- E = 33.5 + 1.47 (20 - T) kJ/mol below 20 degC.
    fhp_slope = 1470.,
  },
  strength = {
    -- An ordinary C30/37 mix: about 25 MPa after 7 days and 35 MPa after 28 days
    -- at 20 degC in both forms. Replace with the mix's laboratory calibration.
    form = "LOGARITHMIC",
    log_a = -36.5,
    log_b = 7.2,
    hyperbolic_limiting_strength = 40.,
    hyperbolic_rate_constant = 0.0125,
    hyperbolic_offset_hours = 6.,
    -- Vertical formwork removal (MPa). Or a fraction of f'c, e.g.
    -- required_fraction_of_specified_strength = 0.7, specified_strength = 30.
    required_strength = 5.,
  },
  pour = {
    -- Unknown until the site file sets it, e.g. "2026-06-01T08:00:00Z".
    default_pour_time = "",
    -- e.g. pour_time_by_wall = { ["wall 3"] = "2026-06-01T20:00:00Z" },
    pour_time_by_wall = {},
  },
  alerts = {
    -- ACI 306R minimum for massive sections (degC).
    minimum_temperature = 5.,
    -- degC per hour.
    max_cooling_rate = 3.,
    min_cooling_interval_hours = 0.5,
    -- ACI 207.1R / CIRIA C660 differential limit (degC).
    max_differential = 20.,
  },
  forecast = {
    -- Or "DAILY_PROFILE" (daily_profile, 24 values in degC from 00:00 local
    -- time) or "FORECAST_CSV" (forecast_csv = "weather.csv": time,temperature).
    temperature = "HOLD_LAST_TEMPERATURE",
    daily_profile = {},
    profile_utc_offset_hours = 0.,
    forecast_csv = "",
    -- Thermal camera accuracy plus the weather's surprises (degC).
    temperature_uncertainty = 3.,
    rate_samples = 2,
    horizon_hours = 672.,
    -- The slowest 5 % of a wall's points decide.
    wall_fraction = 0.95,
    -- e.g. 72 for formwork planned to come off 3 days after the pour.
    planned_hours_after_pour = 0.,
  },
  report = {
    -- 10 cm measurement grid: 4 pixels per point.
    image_pixels_per_metre = 40.,
    max_image_size = 1200,
    max_alert_plots_per_wall = 4,
    max_alerts_listed_per_wall = 20,
    -- About 1 MB of the report per 40000 points.
    view3d_max_points = 60000,
  },
}
