# yaml-language-server: $schema=../../../../playbook/playbook.schema.json
# The smallest useful playbook: one strategy, one formation, one role.
format: 1
name: Minimal
field: spl
team_size: 1
default_strategy: sOnly

strategies:
  sOnly:
    formations:
      - formation: Alone

formations:
  Alone:
    roles:
      - CHASER

roles:
  CHASER:
    sub_roles:
      - sub_role: CHASE

sub_roles:
  CHASE:
    position: {type: ball_offset, offset: [0, 0]}
