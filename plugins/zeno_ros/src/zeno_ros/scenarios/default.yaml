# The RAMI-like world of thesis figure 6: a 44 m square safe area, the yellow gate in the north-east,
# the buoy field in the south-west. Points are in metres from the origin (north, east); latitude and
# longitude work too. The origin puts the NW quadrant centre at the thesis's 44.09594791, 9.86475898.
origin: {latitude: 44.09585808, longitude: 9.86488406}
start: {north: 0.0, east: 0.0, yaw: 0.0}
safe_area:
  - {north: -22.0, east: -22.0}
  - {north: 22.0, east: -22.0}
  - {north: 22.0, east: 22.0}
  - {north: -22.0, east: 22.0}
gate:  # two yellow buoys, 3 m apart on an east-west line
  - {north: 12.0, east: 8.5}
  - {north: 12.0, east: 11.5}
buoy_area: {north: -10.0, east: -10.0, radius: 5.0}
buoys:
  - {color: black, north: -11.0, east: -8.0}
  - {color: red, north: -8.5, east: -11.0}
  - {color: white, north: -12.0, east: -12.0}
vehicle: {max_speed: 1.0, max_yaw_rate: 60.0, acceptance_radius: 0.3}
perception: {range_m: 1.0, fov_deg: 120.0, miss_probability: 0.0, position_noise_m: 0.0}
survey_spacing: 1.4
time_step: 0.05
