openapi: 3.1.0
info:
  title: bangbang
  description: |-
    Exact time-optimal (bang-bang) control of the double integrator ẍ = u, |u| ≤ u_max, from (x0, v0) to the origin.

    Every operation takes its parameters either as a query string (GET) or as one JSON object (POST, application/json), with the same names and rules. Errors are RFC 9457 application/problem+json objects whose `detail` names the parameter and what is allowed.
  license:
    name: MIT OR Apache-2.0
  version: 0.1.0
paths:
  /healthz:
    get:
      tags:
      - service
      summary: Liveness.
      operationId: healthz
      responses:
        '200':
          description: The service is up
          content:
            text/plain:
              schema:
                type: string
              example: ok
  /solve:
    get:
      tags:
      - solver
      summary: Solve by query string.
      description: |-
        The time-optimal bang-bang solution from (x0, v0) to the origin under |u| ≤ u_max:
        switch time and state, final time, the two controls and the arcs.
      operationId: solve_get
      parameters:
      - name: x0
        in: query
        description: Initial position x0 (m).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 8
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2
      - name: u_max
        in: query
        description: 'Actuator bound u_max (m/s²): the control takes values in [−u_max, u_max].'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
        example: 3
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Solution'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - solver
      summary: Solve by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: solve_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SolveRequest'
        required: true
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Solution'
        '400':
          description: Malformed JSON, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 16 KiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Body not sent as application/json
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /trajectory:
    get:
      tags:
      - solver
      summary: Trajectory by query string.
      description: |-
        Samples of x, v and u over [0, t_final] (the switch instant included), the
        solution, and points of the switching curve; or CSV with `format=csv`.
      operationId: trajectory_get
      parameters:
      - name: x0
        in: query
        description: Initial position x0 (m).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 8
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2
      - name: u_max
        in: query
        description: Actuator bound u_max (m/s²).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
        example: 3
      - name: samples
        in: query
        description: |-
          Number of evenly spaced samples over [0, t_final]; the switch instant is added
          when it is not one of them.
        required: false
        schema:
          type: integer
          format: int32
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: '`json` (default) or `csv` (header `t,x,v,u`, one row per sample).'
        required: false
        schema:
          type: string
          description: Output format of a trajectory.
          enum:
          - json
          - csv
      responses:
        '200':
          description: The sampled trajectory
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Trajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,u
                0,8,2,-3
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - solver
      summary: Trajectory by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: trajectory_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TrajectoryRequest'
        required: true
      responses:
        '200':
          description: The sampled trajectory
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Trajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,u
                0,8,2,-3
        '400':
          description: Malformed JSON, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 16 KiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Body not sent as application/json
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
components:
  schemas:
    ArcBody:
      type: object
      description: One constant-control piece of the optimal trajectory.
      required:
      - u
      - t_start
      - t_end
      - x_start
      - v_start
      - x_end
      - v_end
      properties:
        t_end:
          type: number
          format: double
        t_start:
          type: number
          format: double
        u:
          type: number
          format: double
          description: 'The control on this arc (m/s²): +u_max or −u_max.'
        v_end:
          type: number
          format: double
        v_start:
          type: number
          format: double
        x_end:
          type: number
          format: double
        x_start:
          type: number
          format: double
    CaseBody:
      type: string
      description: |-
        Where the start state lies: `origin`, `on_curve`, `above_curve` (brake first) or
        `below_curve` (push first).
      enum:
      - origin
      - on_curve
      - above_curve
      - below_curve
    CurveBody:
      type: object
      description: Points of the switching curve x = −v|v|/(2·u_max), by v ascending.
      required:
      - x
      - v
      properties:
        v:
          type: array
          items:
            type: number
            format: double
        x:
          type: array
          items:
            type: number
            format: double
    Problem:
      type: object
      description: An RFC 9457 problem details object.
      required:
      - type
      - title
      - status
      - detail
      properties:
        detail:
          type: string
          description: 'What is wrong in this request: the parameter and what is allowed.'
          example: u_max must be a number from 1e-12 to 1e12 (got 0)
        parameter:
          type:
          - string
          - 'null'
          description: The name of the offending parameter, when the problem is about one.
          example: u_max
        status:
          type: integer
          format: int32
          description: The HTTP status code.
          example: 422
          minimum: 0
        title:
          type: string
          description: A short summary of the problem class.
          example: Parameter out of range
        type:
          type: string
          description: A URI reference that identifies the problem class, e.g. `/problems/out-of-range`.
          example: /problems/out-of-range
    Solution:
      type: object
      description: The time-optimal solution.
      required:
      - x0
      - v0
      - u_max
      - case
      - t_final
      - switches
      - arcs
      properties:
        arcs:
          type: array
          items:
            $ref: '#/components/schemas/ArcBody'
          description: Constant-control pieces, contiguous from 0 to t_final; empty at the origin.
        case:
          $ref: '#/components/schemas/CaseBody'
        first_control:
          type:
          - number
          - 'null'
          format: double
          description: The control from t = 0 (m/s²); null at the origin.
        second_control:
          type:
          - number
          - 'null'
          format: double
          description: The control after the switch (m/s²); null when there is no switch.
        switches:
          type: integer
          format: int32
          description: 'Number of switches: 0 or 1.'
          maximum: 1
          minimum: 0
        t_final:
          type: number
          format: double
          description: Minimum time to reach the origin (s).
        t_switch:
          type:
          - number
          - 'null'
          format: double
          description: When the control flips (s); null when there is no switch.
        u_max:
          type: number
          format: double
        v0:
          type: number
          format: double
        v_switch:
          type:
          - number
          - 'null'
          format: double
          description: Velocity at the switch (m/s); null when there is no switch.
        x0:
          type: number
          format: double
        x_switch:
          type:
          - number
          - 'null'
          format: double
          description: Position at the switch (m); null when there is no switch.
    SolveRequest:
      type: object
      description: The start state and the actuator bound.
      required:
      - x0
      - v0
      - u_max
      properties:
        u_max:
          type: number
          format: double
          description: 'Actuator bound u_max (m/s²): the control takes values in [−u_max, u_max].'
          example: 3
          maximum: 1000000000000
          minimum: 1e-12
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          example: 2
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          example: 8
          maximum: 1000000000000
          minimum: -1000000000000
    Trajectory:
      type: object
      description: |-
        A sampled trajectory: columnar arrays of equal length, the solution, and the
        switching curve over the trajectory's extent.
      required:
      - solution
      - t
      - x
      - v
      - u
      - switching_curve
      properties:
        solution:
          $ref: '#/components/schemas/Solution'
        switching_curve:
          $ref: '#/components/schemas/CurveBody'
        t:
          type: array
          items:
            type: number
            format: double
          description: Times (s), from 0 to t_final, ascending, the switch instant included.
        u:
          type: array
          items:
            type: number
            format: double
          description: Control applied from each time on (m/s²); 0 at t_final.
        v:
          type: array
          items:
            type: number
            format: double
          description: Velocity at each time (m/s).
        x:
          type: array
          items:
            type: number
            format: double
          description: Position at each time (m).
    TrajectoryRequest:
      type: object
      description: The start state, the bound, and how to sample the trajectory.
      required:
      - x0
      - v0
      - u_max
      properties:
        format:
          oneOf:
          - type: string
            description: Output format of a trajectory.
            enum:
            - json
            - csv
          - type: 'null'
          description: '`json` (default) or `csv` (header `t,x,v,u`, one row per sample).'
        samples:
          type:
          - integer
          - 'null'
          format: int32
          description: |-
            Number of evenly spaced samples over [0, t_final]; the switch instant is added
            when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        u_max:
          type: number
          format: double
          description: Actuator bound u_max (m/s²).
          example: 3
          maximum: 1000000000000
          minimum: 1e-12
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          example: 2
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          example: 8
          maximum: 1000000000000
          minimum: -1000000000000
tags:
- name: solver
  description: The exact time-optimal solution
