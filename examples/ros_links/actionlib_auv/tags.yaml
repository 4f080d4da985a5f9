# The goal each tag sends to /auv/mission (fields of auv_msgs/MissionGoal).
missions:
  survey area: {name: survey, depth: 10.0, radius: 50.0}
  inspect hull: {name: inspect, depth: 3.0, radius: 0.0}
  hold station: {name: hold, depth: 5.0, radius: 0.0}
  return home: {name: home, depth: 0.0, radius: 0.0}
  stop: {}
aliases:
  survey and return: [survey area, return home]
