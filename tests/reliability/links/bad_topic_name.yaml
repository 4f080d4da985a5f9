# expect: bad_topic_name\.yaml:4: start\.topic: 'corpus start' is no ROS name: segments of letters, digits and _ that start with a letter, separated by single '/', e\.g\. /auv/start
transport: ros1
messages: msg
start: {topic: corpus start, type: link_msgs/Start, table: tables/good.yaml, tag_field: name, id_field: id,
        stop_fields: {kind: 4}, cancel_fields: {kind: 0}, give_up: cancel, deadline_s: 4.0}
status: {topic: /corpus/status, type: link_msgs/Status, id_field: id, tag_field: name, state_field: state,
         reason_field: reason}
objects: {topic: /corpus/found, type: link_msgs/Found, memory: {contacts_found: names}}
heartbeat: {topic: /corpus/odom, type: nav_msgs/Odometry}
