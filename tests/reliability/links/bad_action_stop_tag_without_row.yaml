# expect: bad_action_stop_tag_without_row\.yaml:4: action\.stop_tags\.0: stop tag 'halt' has no row in the table
transport: ros1_action
messages: msg
action: {name: /corpus/mission, type: link_msgs/Mission, table: tables/goals.yaml, stop_tags: [halt], deadline_s: 4.0}
feedback: {text_field: message}
result: {reason_field: detail, state_field: outcome, states: {DONE: SUCCESS, FAILED: FAILURE}, memory: {contacts_found: contacts}}
