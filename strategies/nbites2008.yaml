# yaml-language-server: $schema=../playbook/playbook.schema.json
#
# The coordinated system of the Northern Bites 2008 report (section 4.2), on the 6 x 4 m Nao
# field of that year: a goalie and three field players, one strategy (sWin), five formations
# (Kickoff, Finder, Goalbox, KickoffPlay, Normal) and the five roles CHASER, ATTACKER, DEFENDER,
# SEARCHER and GOALIE, refined by sub-roles.
#
# Reading guide. Field frame: metres, origin at the centre spot, +x toward the opponent goal,
# +y to the left. On this field the outer lines are at x = +-3 and y = +-2, the own goal line
# is x = -3, and the own goal box (the seed's "goalbox") is x in [-3, -2.4], y in [-1.5, 1.5].
# The centre circle has a radius of 0.6 m; the goal posts stand at y = +-0.75.
#
# Quoted phrases are from the report (seed/000, sections 4.2.1 to 4.2.6).

format: 1
name: Northern Bites 2008
description: >
  sWin, the strategy of the Northern Bites 2008 report: Kickoff set-ups (with variants for one
  and two field players), Kickoff Play, Goalbox, Finder and Normal with chase-time role
  switching, for a goalie and three field players on the 2008 Nao field.
field: nao2008
team_size: 4            # "a goalie and three field players"
goalie_number: 1        # robots are numbered 1-4; 1 keeps goal
goalie: {role: GOALIE}  # the goalie's role in every formation (its sub-role follows the ball)
default_strategy: sWin  # "For competition last year we had only one strategy sWin()"

strategies:
  sWin:
    # The first formation whose condition holds is used; the last one (Normal) otherwise.
    # The order encodes which situation wins when several hold at once.
    formations:
      # Before play (READY and SET; INITIAL answers the same, though the robots sit): the
      # kick-off set-up. First, because none of the in-play formations apply yet.
      - formation: Kickoff
        when: {game_state: [INITIAL, READY, SET]}
      # "a global fall back in case all robots lose track of the ball's position. If no robot
      # has seen a ball within the past five seconds". Before Goalbox and KickoffPlay: with
      # the ball lost, where it was last seen no longer counts.
      - formation: Finder
        when: {ball_lost_for: 5}
      # "whenever the ball moves into the teams own goalbox". The field players give up the
      # ball only once it is "more than five centimeters into the box": the box (x -3..-2.4,
      # y -1.5..1.5) less 5 cm on the sides a ball enters by, kept up to the goal line. The
      # goalie already chases it 5 cm outside (see GOALIE), "an effective ten centimeter
      # buffer" in which both may go for it. Before KickoffPlay: a ball in our box is one of
      # the "unexpected" things that end Kickoff Play early.
      - formation: Goalbox
        when: {ball_in_rect: {min: [-3.0, -1.45], max: [-2.45, 1.45]}}
      # "the first formation called will always be Kickoff Play": for the first seconds after
      # the kick-off the robots keep the roles they set up in.
      - formation: KickoffPlay
        when: {since_kickoff_below: 10}
      # "The vast majority of play occurs inside of the Normal formation".
      - formation: Normal

formations:
  Kickoff:
    # "prior to kickoff robot A will always setup in position to start playing defense,
    # robot B will be in the center ready to become the chaser, and robot C will be on the
    # wing ready to become the attacker." Nobody chases during READY/SET, so the slots are
    # shared out by least total distance, each pinned to its set-up point.
    assign: min_distance
    roles:
      - {role: CHASER, sub_role: KICKOFF_CENTRE}      # robot B
      - {role: DEFENDER, sub_role: KICKOFF_DEFENDER}  # robot A
      - {role: ATTACKER, sub_role: KICKOFF_WING}      # robot C
    # "specifies different positioning setups for having only one or two field players"
    roles_by_players:
      1: [{role: CHASER, sub_role: KICKOFF_CENTRE}]   # a lone player must be the one to chase
      2:                                              # no wing: the defender stands further
        - {role: CHASER, sub_role: KICKOFF_CENTRE}    # up, to cover the whole own half
        - {role: DEFENDER, sub_role: KICKOFF_SWEEPER}

  KickoffPlay:
    # "Once play begins all robots will maintain their roles for a specified amount of time,
    # so that robot A will move immediately to his defensive position, robot B will chase the
    # ball, and robot C will move up the wing ready to receive a pass shot forward by robot B."
    # chase_time gives B (central, nearest the ball) the chaser's slot and A (nearest our
    # goal) the defender's; hold keeps those roles for the 10 s of Kickoff Play.
    assign: chase_time
    hold: 10
    roles:
      - CHASER
      - DEFENDER
      - {role: ATTACKER, sub_role: KICKOFF_WING_RUN}

  Goalbox:
    # "the goalie becomes responsible for controlling the ball and all three field players
    # stay out of the goalbox, so that an 'illegal defender' penalty is not incurred ...
    # two of the field players stand to the side of the goalbox in hopes of receiving an
    # outlet pass from the keeper while the third robot waits near midfield ... The roles
    # here are prescribed as DEFENDER, DEFENDER, and ATTACKER with the sub-roles for the two
    # defenders specifying that one should maintain a left deep back position, while the
    # other plays a right deep back role."
    # "For all other formations the roles would be determined based on finding the least
    # distance to be moved by all three field players".
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}
      - {role: DEFENDER, sub_role: RIGHT_DEEP_BACK}
      - {role: ATTACKER, sub_role: MIDFIELD_WAIT}

  Finder:
    # "all robots will move to predetermined positions on the field in order to optimize
    # viewing of the entire field in hopes of finding the ball, two robots will be placed in
    # static positions while a third robot begins to roam a predefined path."
    # The roamer comes first: with fewer robots, walking a path covers the most ground.
    assign: min_distance
    roles:
      - {role: SEARCHER, sub_role: SEARCH_ROAM}
      - {role: SEARCHER, sub_role: SEARCH_LEFT_BACK}
      - {role: SEARCHER, sub_role: SEARCH_RIGHT_BACK}
    roles_by_players:
      2:  # one static robot only: in the middle of the own half rather than on one side
        - {role: SEARCHER, sub_role: SEARCH_ROAM}
        - {role: SEARCHER, sub_role: SEARCH_CENTRE_BACK}

  Normal:
    # "having one, and only one, robot chase the ball at any given time": the robot with the
    # least chase time takes the first slot (its target is the ball), the robot nearest our
    # goal of the others the second ("distance to own goal"), the last one the third.
    # With fewer robots the first slots are kept: a chaser, then a defender.
    assign: chase_time
    roles:
      - CHASER
      - DEFENDER
      - ATTACKER

roles:
  CHASER:
    sub_roles:
      # "CHASE_AROUND_BOX which is only used when the chaser's own goalbox lies between the
      # chaser and the ball". The chaser normally comes from upfield, so that is the case
      # when the ball is in or close to our goal box; 40 cm around it is our approximation.
      # The sub-role's flag keeps its target out of the box.
      - sub_role: CHASE_AROUND_BOX
        when: {ball_in: {region: own_goal_box, margin: 0.4}}
      # "CHASE_NORMAL which says the standard chase behavior should be used"
      - sub_role: CHASE_NORMAL
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: KICKOFF_CENTRE

  DEFENDER:
    sub_roles:
      - sub_role: DEFEND_NORMAL
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: LEFT_DEEP_BACK
      - sub_role: RIGHT_DEEP_BACK
      - sub_role: KICKOFF_DEFENDER
      - sub_role: KICKOFF_SWEEPER

  ATTACKER:
    # The supporting attacker waits upfield on the wing away from the ball, ready for a pass
    # or a rebound, and out of the chaser's way.
    sub_roles:
      - sub_role: ATTACK_RIGHT_WING
        when: {ball_side: left}
      - sub_role: ATTACK_LEFT_WING
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: MIDFIELD_WAIT
      - sub_role: KICKOFF_WING
      - sub_role: KICKOFF_WING_RUN

  SEARCHER:
    # "SEARCHER ... is used only for the FINDER formation", whose slots pin its sub-roles.
    sub_roles:
      - sub_role: SEARCH_ROAM
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: SEARCH_LEFT_BACK
      - sub_role: SEARCH_RIGHT_BACK
      - sub_role: SEARCH_CENTRE_BACK

  GOALIE:
    sub_roles:
      # "the goalie will chase the ball if the ball comes within the area of his goalbox
      # extended five centimeters in all directions".
      - sub_role: GOALIE_CHASE
        when: {ball_in: {region: own_goal_box, margin: 0.05}}
      - sub_role: GOALIE_NORMAL

sub_roles:
  # ---- chaser. In a chase_time formation the chaser's target is the ball itself, so these
  # positions matter only where a chaser slot is filled by distance (Kickoff pins its own).
  CHASE_NORMAL:
    position: {type: ball_offset, offset: [0, 0]}
  CHASE_AROUND_BOX:
    position: {type: ball_offset, offset: [0, 0]}
    # "potential fields be used for finding a path that will keep the chaser from incurring a
    # penalty for illegal defender": here, the target is kept 5 cm outside the own goal box.
    flags: [avoid_own_goal_box]

  # ---- defender in play: between the ball and our goal, drawn for eight ball positions on
  # the left half and mirrored for the right half (mirror_y), blended in between.
  DEFEND_NORMAL:
    position:
      type: samples
      mirror_y: true
      samples:
        # ball deep in the opponent half: hold the edge of our third, a little toward it
        - {ball: [3.0, 0.0], at: [-1.0, 0.0]}
        - {ball: [3.0, 2.0], at: [-1.0, 0.6]}
        # ball at midfield: about halfway back, on the line from the ball to our goal
        - {ball: [0.0, 0.0], at: [-1.6, 0.0]}
        - {ball: [0.0, 2.0], at: [-1.6, 0.9]}
        # ball in our half: close the angle in front of the goal box
        - {ball: [-1.5, 0.0], at: [-2.1, 0.0]}
        - {ball: [-1.5, 2.0], at: [-2.1, 1.2]}
        # ball at our goal line: just in front of the box (the goalie's), or beside it
        - {ball: [-3.0, 0.0], at: [-2.25, 0.0]}
        - {ball: [-3.0, 2.0], at: [-2.6, 1.7]}
    # blending two points outside the box can give one inside it; the flag keeps the
    # defender out ("all three field players stay out of the goalbox").
    flags: [avoid_own_goal_box]

  # ---- Goalbox: "stand to the side of the goalbox in hopes of receiving an outlet pass".
  # y is fixed 30 cm outside the box's side line; x follows the ball, 30 cm ahead of it,
  # between 0.2 m from our goal line and level with the front of the box: a y-line of the 2008
  # editor (min y == max y).
  RIGHT_DEEP_BACK:
    position: {type: ball_offset, offset: [0.3, 0], min: [-2.8, -1.8], max: [-2.4, -1.8]}
  LEFT_DEEP_BACK:
    position: {type: mirror, of: RIGHT_DEEP_BACK}   # the same, on the left side
  # "the third robot waits near midfield ready to get any balls placed back in at midfield
  # after going out the end line"; just on our side of the centre spot.
  MIDFIELD_WAIT:
    position: {type: point, at: [-0.2, 0.0]}

  # ---- attacker in play: upfield of the ball by 1 m (never deeper than 0.5 m into our half,
  # never past 0.8 m from their goal line), 1 m in from the touch line on the far wing.
  ATTACK_RIGHT_WING:
    position: {type: ball_offset, offset: [1.0, 0], min: [-0.5, -1.0], max: [2.2, -1.0]}
  ATTACK_LEFT_WING:
    position: {type: mirror, of: ATTACK_RIGHT_WING}
  # Kickoff Play: robot C "will move up the wing" it set up on (the left), 1 m ahead of the
  # ball, at least 0.5 m into the opponent half.
  KICKOFF_WING_RUN:
    position: {type: ball_offset, offset: [1.0, 0], min: [0.5, 1.3], max: [2.2, 1.3]}

  # ---- kick-off set-ups (READY / SET), all in our half.
  KICKOFF_CENTRE:     # robot B: "in the center ready to become the chaser", just outside the
    position: {type: point, at: [-0.65, 0.0]}   # centre circle (legal for either kick-off)
  KICKOFF_DEFENDER:   # robot A: "in position to start playing defense", in front of the box
    position: {type: point, at: [-1.9, 0.0]}
  KICKOFF_WING:       # robot C: "on the wing ready to become the attacker"
    position: {type: point, at: [-0.5, 1.3]}
  KICKOFF_SWEEPER:    # two field players: the defender a little further up the middle
    position: {type: point, at: [-1.5, 0.0]}

  # ---- Finder: two static look-outs covering our half, facing up the field, and a roamer
  # walking a loop through the opponent half at the 2008 walk's 0.2 m/s.
  SEARCH_LEFT_BACK:
    position: {type: point, at: [-1.5, 1.0]}
    heading: {type: face_opponent_goal}
  SEARCH_RIGHT_BACK:
    position: {type: mirror, of: SEARCH_LEFT_BACK}
    heading: {type: face_opponent_goal}
  SEARCH_CENTRE_BACK:
    position: {type: point, at: [-1.5, 0.0]}
    heading: {type: face_opponent_goal}
  SEARCH_ROAM:
    position:
      type: path
      waypoints: [[0.5, 1.3], [2.2, 1.3], [2.2, -1.3], [0.5, -1.3]]
      speed: 0.2
      closed: true

  # ---- goalie: on a line 20 cm in front of the goal line, following the ball across but
  # staying inside the posts; on the ball when it is within 5 cm of the box.
  GOALIE_NORMAL:
    position: {type: ball_offset, offset: [0, 0], min: [-2.8, -0.6], max: [-2.8, 0.6]}
  GOALIE_CHASE:
    position: {type: ball_offset, offset: [0, 0], min: [-3.0, -1.55], max: [-2.35, 1.55]}
