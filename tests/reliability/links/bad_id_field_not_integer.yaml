# expect: bad_id_field_not_integer\.yaml:6: status\.id_field: link_msgs/Status\.name is string, not an integer
transport: ros1
messages: msg
start: {topic: /corpus/start, type: link_msgs/Start, table: tables/good.yaml, tag_field: name, id_field: id,
        stop_fields: {kind: 4}, cancel_fields: {kind: 0}, give_up: cancel, deadline_s: 4.0}
status: {topic: /corpus/status, type: link_msgs/Status, id_field: name, tag_field: name, state_field: state,
         reason_field: reason}
objects: {topic: /corpus/found, type: link_msgs/Found, memory: {contacts_found: names}}
heartbeat: {topic: /corpus/odom, type: nav_msgs/Odometry}
