# expect: bad_pattern_unknown_group\.yaml:6: status\.pattern: pattern group 'when' is none the link reads
transport: ros1
messages: msg
start: {topic: /corpus/start, type: link_msgs/Start, table: tables/good.yaml, tag_field: name, id_field: id,
        stop_fields: {kind: 4}, cancel_fields: {kind: 0}, give_up: cancel, deadline_s: 4.0}
status: {topic: /corpus/status, type: link_msgs/Status, text_field: name, pattern: '(?P<id>[0-9]+):(?P<state>[A-Z]+)@(?P<when>.*)'}
objects: {topic: /corpus/found, type: link_msgs/Found, memory: {contacts_found: names}}
heartbeat: {topic: /corpus/odom, type: nav_msgs/Odometry}
