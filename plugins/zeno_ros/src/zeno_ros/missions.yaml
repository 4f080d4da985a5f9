# Name tag -> Set Info Mission Manager (SIMM) message, as in thesis 6.2. Re-read at every dispatch:
# edit a mission or add one and the next dispatch uses it. mission_tag: 1 go to waypoint, 2 pass
# through the gate, 3 survey, 4 stop (no tree: aborts the running mission), 5 find the buoy,
# 6 make the move based on the buoy, 7 map the area. yaw in degrees clockwise from north; radius in m.
# Coordinates are those of the bundled scenario (scenarios/default.yaml).
missions:
  "go to NW goal":
    mission_id: 0
    mission_tag: 1
    latitude: 44.09594791  # NW subarea center
    longitude: 9.86475898  # NW subarea center
    depth: 0.0
    yaw: 0.0
    radius: 2.0
    use_yaw: true
    use_spiral: false
    color: ""
    description: "Goal NW - Northwest subarea center"
  "go to NE goal":
    mission_id: 1
    mission_tag: 1
    latitude: 44.09594791  # NE subarea center
    longitude: 9.86500914  # NE subarea center
    depth: 0.0
    yaw: 0.0
    radius: 2.0
    use_yaw: true
    use_spiral: false
    color: ""
    description: "Goal NE - Northeast subarea center"
  "go to SW goal":
    mission_id: 2
    mission_tag: 1
    latitude: 44.09576825  # SW subarea center
    longitude: 9.86475898  # SW subarea center
    depth: 0.0
    yaw: 0.0
    radius: 2.0
    use_yaw: true
    use_spiral: false
    color: ""
    description: "Goal SW - Southwest subarea center"
  "go to SE goal":
    mission_id: 3
    mission_tag: 1
    latitude: 44.09576825  # SE subarea center
    longitude: 9.86500914  # SE subarea center
    depth: 0.0
    yaw: 0.0
    radius: 2.0
    use_yaw: true
    use_spiral: false
    color: ""
    description: "Goal SE - Southeast subarea center"
  "NW quadrant survey":
    mission_id: 4
    mission_tag: 3
    latitude: 44.09594791  # NW subarea center
    longitude: 9.86475898  # NW subarea center
    depth: 0.0
    yaw: 0.0
    radius: 8.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Survey NW - lawnmower over the northwest subarea"
  "NE quadrant survey":
    mission_id: 5
    mission_tag: 3
    latitude: 44.09594791  # NE subarea center
    longitude: 9.86500914  # NE subarea center
    depth: 0.0
    yaw: 0.0
    radius: 8.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Survey NE - lawnmower over the northeast subarea"
  "SW quadrant survey":
    mission_id: 6
    mission_tag: 3
    latitude: 44.09576825  # SW subarea center
    longitude: 9.86475898  # SW subarea center
    depth: 0.0
    yaw: 0.0
    radius: 8.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Survey SW - lawnmower over the southwest subarea"
  "SE quadrant survey":
    mission_id: 7
    mission_tag: 3
    latitude: 44.09576825  # SE subarea center
    longitude: 9.86500914  # SE subarea center
    depth: 0.0
    yaw: 0.0
    radius: 8.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Survey SE - lawnmower over the southeast subarea"
  "central survey":
    mission_id: 8
    mission_tag: 3
    latitude: 44.09585808  # map center
    longitude: 9.86488406  # map center
    depth: 0.0
    yaw: 0.0
    radius: 6.0
    use_yaw: false
    use_spiral: true
    color: ""
    description: "Survey center - spiral from the map center"
  "go to received goal":
    mission_id: 9
    mission_tag: 1
    latitude: 44.09581316  # goal received from the judges
    longitude: 9.86507168  # goal received from the judges
    depth: 0.0
    yaw: 90.0
    radius: 2.0
    use_yaw: true
    use_spiral: false
    color: ""
    description: "Goal received - reach the given coordinates facing east"
  "cross gate":
    mission_id: 10
    mission_tag: 2
    latitude: 44.09594791  # NE subarea center, where the gate is
    longitude: 9.86500914  # NE subarea center, where the gate is
    depth: 0.0
    yaw: 0.0
    radius: 5.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Gate - find both yellow buoys and pass between them"
  "map buoy area A":
    mission_id: 11
    mission_tag: 7
    latitude: 44.09576825  # plan A: SE subarea
    longitude: 9.86500914  # plan A: SE subarea
    depth: 0.0
    yaw: 0.0
    radius: 5.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Map buoys plan A - survey the SE subarea; succeeds only if every buoy is found"
  "map buoy area B":
    mission_id: 12
    mission_tag: 7
    latitude: 44.09576825  # plan B: SW buoy area
    longitude: 9.86475898  # plan B: SW buoy area
    depth: 0.0
    yaw: 0.0
    radius: 6.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Map buoys plan B - survey the SW buoy area; succeeds only if every buoy is found"
  "make move black A":
    mission_id: 13
    mission_tag: 6
    latitude: 44.09576825  # plan A: SE subarea
    longitude: 9.86500914  # plan A: SE subarea
    depth: 0.0
    yaw: 0.0
    radius: 5.0
    use_yaw: false
    use_spiral: false
    color: "black"
    description: "Move black plan A - find the black buoy in the SE subarea if not yet found, then a diamond around it"
  "make move red A":
    mission_id: 14
    mission_tag: 6
    latitude: 44.09576825  # plan A: SE subarea
    longitude: 9.86500914  # plan A: SE subarea
    depth: 0.0
    yaw: 0.0
    radius: 5.0
    use_yaw: false
    use_spiral: false
    color: "red"
    description: "Move red plan A - find the red buoy in the SE subarea if not yet found, then a diamond around it"
  "make move white A":
    mission_id: 15
    mission_tag: 6
    latitude: 44.09576825  # plan A: SE subarea
    longitude: 9.86500914  # plan A: SE subarea
    depth: 0.0
    yaw: 0.0
    radius: 5.0
    use_yaw: false
    use_spiral: false
    color: "white"
    description: "Move white plan A - find the white buoy in the SE subarea if not yet found, then a diamond around it"
  "make move black B":
    mission_id: 16
    mission_tag: 6
    latitude: 44.09576825  # plan B: SW buoy area
    longitude: 9.86475898  # plan B: SW buoy area
    depth: 0.0
    yaw: 0.0
    radius: 6.0
    use_yaw: false
    use_spiral: false
    color: "black"
    description: "Move black plan B - find the black buoy in the SW buoy area if not yet found, then a diamond around it"
  "make move red B":
    mission_id: 17
    mission_tag: 6
    latitude: 44.09576825  # plan B: SW buoy area
    longitude: 9.86475898  # plan B: SW buoy area
    depth: 0.0
    yaw: 0.0
    radius: 6.0
    use_yaw: false
    use_spiral: false
    color: "red"
    description: "Move red plan B - find the red buoy in the SW buoy area if not yet found, then a diamond around it"
  "make move white B":
    mission_id: 18
    mission_tag: 6
    latitude: 44.09576825  # plan B: SW buoy area
    longitude: 9.86475898  # plan B: SW buoy area
    depth: 0.0
    yaw: 0.0
    radius: 6.0
    use_yaw: false
    use_spiral: false
    color: "white"
    description: "Move white plan B - find the white buoy in the SW buoy area if not yet found, then a diamond around it"
  "stop_mission":
    mission_id: 19
    mission_tag: 4
    latitude: 44.09585808  # unused
    longitude: 9.86488406  # unused
    depth: 0.0
    yaw: 0.0
    radius: 2.0
    use_yaw: false
    use_spiral: false
    color: ""
    description: "Stop - stop the guidance and declare the running mission aborted"
aliases:
  "make move A": ["make move black A", "make move red A", "make move white A"]
  "make move B": ["make move black B", "make move red B", "make move white B"]
