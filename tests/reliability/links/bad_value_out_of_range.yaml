# expect: tables/out_of_range\.yaml:3: missions\.survey\.kind: 300 is out of range for uint8 \(0\.\.255\)
transport: ros1
messages: msg
start: {topic: /corpus/start, type: link_msgs/Start, table: tables/out_of_range.yaml, tag_field: name, id_field: id,
        stop_fields: {kind: 4}, cancel_fields: {kind: 0}, give_up: cancel, deadline_s: 4.0}
status: {topic: /corpus/status, type: link_msgs/Status, id_field: id, tag_field: name, state_field: state,
         reason_field: reason}
objects: {topic: /corpus/found, type: link_msgs/Found, memory: {contacts_found: names}}
heartbeat: {topic: /corpus/odom, type: nav_msgs/Odometry}
