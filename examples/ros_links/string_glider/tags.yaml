# The mission name each tag sends to the glider.
missions:
  survey the box: {data: survey_box}
  go to the waypoint: {data: goto_wp1}
  come home: {data: return_home}
  abort: {data: abort}
