# expect: bad_cancel_without_id\.yaml:5: start\.give_up: give_up: cancel drops a start by its id, and starts carry none
transport: ros1
messages: msg
start: {topic: /corpus/start, type: link_msgs/Start, table: tables/good.yaml, tag_field: name,
        stop_fields: {kind: 4}, cancel_fields: {kind: 0}, give_up: cancel, deadline_s: 4.0}
status: {topic: /corpus/status, type: link_msgs/Status, tag_field: name, state_field: state,
         reason_field: reason}
objects: {topic: /corpus/found, type: link_msgs/Found, memory: {contacts_found: names}}
heartbeat: {topic: /corpus/odom, type: nav_msgs/Odometry}
