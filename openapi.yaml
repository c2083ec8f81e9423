openapi: 3.1.0
info:
  title: bangbang
  description: |-
    Exact time-optimal (bang-bang) control, as numbers and as figures: the double integrator ẍ = u with any target, asymmetric bounds and velocity limits; jerk-limited S-curves; the harmonic oscillator x'' + ω²x = u, which switches more the farther it starts from rest; and the swing-free crane, three switches and no sway left. Every answer is exact to floating-point accuracy.

    Every operation takes its parameters either as a query string (GET) or as one JSON object (POST, application/json), with the same names and rules. Errors are RFC 9457 application/problem+json objects whose `detail` names the parameter and what is allowed.
  license:
    name: MIT OR Apache-2.0
  version: 0.1.0
paths:
  /axes/figure/{file}:
    get:
      tags:
      - figures
      summary: A chart of the many-axes move, as SVG or PNG.
      description: |-
        `path` (the tool's path in the plane of axes 1 and 2, for none, time and phase
        synchronization at once; a given duration applies to time and phase) or `motion`
        (v(t) of axes 1 and 2 for the synchronization asked). The parameters are the GET
        form of `/axes/solve`, with the image's `width`, `height` and `theme`.
      operationId: axes_figure
      parameters:
      - name: file
        in: path
        description: 'The chart and the format: path or motion, .svg or .png'
        required: true
        schema:
          type: string
          description: The chart and the image format
          enum:
          - path.svg
          - path.png
          - motion.svg
          - motion.png
      - name: x0
        in: query
        description: The axis's start position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 0.0
      - name: v0
        in: query
        description: 'The axis''s start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a0
        in: query
        description: 'The axis''s start acceleration (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: x_target
        in: query
        description: The axis's target position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 3.0
      - name: v_target
        in: query
        description: 'The axis''s velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_target
        in: query
        description: 'The axis''s acceleration at the target (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0. Absent: no velocity limit.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 1.0
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0. Absent: −v_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: the control''s bound in second order (required there), a limit in third. Absent: no acceleration limit (third order only).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 2.0
      - name: a_min
        in: query
        description: 'Lower acceleration limit a_min (m/s²), < 0. Absent: −a_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order. Absent: second order (the acceleration is the control).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 5.0
      - name: synchronization
        in: query
        description: 'time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start''s and target''s velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.'
        required: false
        schema:
          type: string
          default: time
          enum:
          - time
          - phase
          - none
      - name: duration
        in: query
        description: 'A duration for the move (s), at least its least one and outside every axis''s blocked spans: every axis then arrives exactly then (time or phase). Absent: the least time.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: width
        in: query
        description: Width of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 800
          maximum: 4096
          minimum: 16
      - name: height
        in: query
        description: Height of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 500
          maximum: 4096
          minimum: 16
      - name: theme
        in: query
        description: 'light or dark: the page''s palette in either colour scheme.'
        required: false
        schema:
          type: string
          default: light
          enum:
          - light
          - dark
      responses:
        '200':
          description: The figure
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No figure of that name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or a problem the axes cannot solve (see /axes/solve)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Every PNG renderer is busy (Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /axes/solve:
    get:
      tags:
      - axes
      summary: Many axes by query string.
      description: |-
        Each per-axis parameter is a comma-separated list, one value per axis (`x0=0,1`),
        or one value for every axis (`v_max=1`). Every axis arrives at the least common
        time (`synchronization=time`), on a straight line (`phase`), or each in its own
        least time (`none`). Second order (no j_max) takes any start and target velocity;
        third order (j_max on every axis) moves from rest to rest.
      operationId: axes_solve_get
      parameters:
      - name: x0
        in: query
        description: The axis's start position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 0.0
      - name: v0
        in: query
        description: 'The axis''s start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a0
        in: query
        description: 'The axis''s start acceleration (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: x_target
        in: query
        description: The axis's target position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 3.0
      - name: v_target
        in: query
        description: 'The axis''s velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_target
        in: query
        description: 'The axis''s acceleration at the target (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0. Absent: no velocity limit.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 1.0
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0. Absent: −v_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: the control''s bound in second order (required there), a limit in third. Absent: no acceleration limit (third order only).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 2.0
      - name: a_min
        in: query
        description: 'Lower acceleration limit a_min (m/s²), < 0. Absent: −a_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order. Absent: second order (the acceleration is the control).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 5.0
      - name: synchronization
        in: query
        description: 'time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start''s and target''s velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.'
        required: false
        schema:
          type: string
          default: time
          enum:
          - time
          - phase
          - none
      - name: duration
        in: query
        description: 'A duration for the move (s), at least its least one and outside every axis''s blocked spans: every axis then arrives exactly then (time or phase). Absent: the least time.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      responses:
        '200':
          description: The solution
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AxesSolution'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, lists of different lengths, the two orders mixed (j_max on some axes only), a start or target outside an axis's limits, or a duration shorter than the least one or inside an axis's blocked span
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - axes
      summary: Many axes by JSON body.
      description: 'The axes as objects, `{"axes": [{"x0": 0, "x_target": 3, "v_max": 1, "a_max": 2, "j_max": 5}, …], "synchronization": "time"}`; the rules are the GET form''s, and a fault inside an axis is named `axes[k].name` (k from 0).'
      operationId: axes_solve_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/AxesSolveRequest'
        required: true
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AxesSolution'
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
          description: Missing, mistyped or out-of-range parameter, lists of different lengths, the two orders mixed (j_max on some axes only), a start or target outside an axis's limits, or a duration shorter than the least one or inside an axis's blocked span
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /axes/trajectory:
    get:
      tags:
      - axes
      summary: Many-axes trajectory by query string.
      description: |-
        Samples of every axis on one time grid, every arc boundary of every axis included:
        `t`, then `x_k`, `v_k` and `a_k` for each axis k from 1, and the solution; or CSV
        with the same header (`format=csv`).
      operationId: axes_trajectory_get
      parameters:
      - name: x0
        in: query
        description: The axis's start position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 0.0
      - name: v0
        in: query
        description: 'The axis''s start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a0
        in: query
        description: 'The axis''s start acceleration (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: x_target
        in: query
        description: The axis's target position (m).
        required: true
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
        example: 3.0
      - name: v_target
        in: query
        description: 'The axis''s velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_target
        in: query
        description: 'The axis''s acceleration at the target (m/s²): third order only, and 0 in this version. Absent: 0 on every axis.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0. Absent: no velocity limit.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 1.0
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0. Absent: −v_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: the control''s bound in second order (required there), a limit in third. Absent: no acceleration limit (third order only).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 2.0
      - name: a_min
        in: query
        description: 'Lower acceleration limit a_min (m/s²), < 0. Absent: −a_max.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: -1.0e-12
            minimum: -1000000000000
          maxItems: 16
        style: form
        explode: false
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order. Absent: second order (the acceleration is the control).'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 16
        style: form
        explode: false
        example: 5.0
      - name: synchronization
        in: query
        description: 'time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start''s and target''s velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.'
        required: false
        schema:
          type: string
          default: time
          enum:
          - time
          - phase
          - none
      - name: duration
        in: query
        description: 'A duration for the move (s), at least its least one and outside every axis''s blocked spans: every axis then arrives exactly then (time or phase). Absent: the least time.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: samples
        in: query
        description: Number of evenly spaced samples over [0, t_final]; every arc boundary of every axis is added exactly when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: json, or csv (header t,x_1,v_1,a_1,x_2,…, one row per sample).
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - csv
      responses:
        '200':
          description: The sampled move
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AxesTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x_1,v_1,a_1,x_2,v_2,a_2
                0,0,0,0,1,0,0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, lists of different lengths, the two orders mixed (j_max on some axes only), a start or target outside an axis's limits, or a duration shorter than the least one or inside an axis's blocked span
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - axes
      summary: Many-axes trajectory by JSON body.
      description: The axes as objects, as `POST /axes/solve` takes them, with `samples` and `format`.
      operationId: axes_trajectory_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/AxesTrajectoryRequest'
        required: true
      responses:
        '200':
          description: The sampled move
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AxesTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x_1,v_1,a_1,x_2,v_2,a_2
                0,0,0,0,1,0,0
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
          description: Missing, mistyped or out-of-range parameter, lists of different lengths, the two orders mixed (j_max on some axes only), a start or target outside an axis's limits, or a duration shorter than the least one or inside an axis's blocked span
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /compare:
    get:
      tags:
      - solver
      summary: Compare criteria by query string.
      description: |-
        At a chosen duration T ≥ t_min, four schedules from (x0, v0) to rest at x_target
        under u_min ≤ u ≤ u_max: the time-optimal one (bang-bang, then rest), the least fuel
        ∫|u| dt (bang-off-bang) and the least energy ∫u² dt (u linear in t, clipped by the
        bounds: not bang-bang), and the least jerk ∫u'² dt (the quintic, where it fits the
        bounds; otherwise the least duration at which it does). Each is sampled over [0, T]
        with its costs; the first three with their arcs, the quintic with its coefficients.
      operationId: compare_get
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
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2.0
      - name: u_max
        in: query
        description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: u_min
        in: query
        description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_target
        in: query
        description: Target position (m).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_target
        in: query
        description: 'Target velocity (m/s): the criteria are compared for a target at rest, so any value but 0 is refused (422 naming v_target).'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_max
        in: query
        description: 'Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_max). Absent: no velocity limit, the only case /compare answers.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: v_min
        in: query
        description: 'Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_min). Absent: no velocity limit, the only case /compare answers.'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: duration
        in: query
        description: 'The duration T (s): every schedule ends at the target at rest at T. At least the minimum time t_min; a shorter one is refused (422 naming duration, with t_min in the detail).'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 6.0
      - name: samples
        in: query
        description: Number of evenly spaced samples of each schedule over [0, duration]; every arc boundary (each switch instant) is added when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      responses:
        '200':
          description: The four schedules
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Comparison'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter; a duration below the minimum time (naming duration, with t_min in the detail); v_target other than 0, or a velocity limit (naming it)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - solver
      summary: Compare criteria by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: compare_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CompareRequest'
        required: true
      responses:
        '200':
          description: The four schedules
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Comparison'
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
          description: Missing, mistyped or out-of-range parameter; a duration below the minimum time (naming duration, with t_min in the detail); v_target other than 0, or a velocity limit (naming it)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /crane/figure/{file}:
    get:
      tags:
      - figures
      summary: A chart of the swing-free crane's move, as SVG or PNG.
      description: |-
        `position` (the trolley's p(t): a parabola is one SVG `Q`), `sway` (the load's
        q(t), beside the plain bang-bang move's, which leaves it swinging) or `control`
        (the trolley's acceleration u(t)), each run on for a sway period and a half after
        the move. The parameters are `/crane/solve`'s, with the image's `width`, `height`
        and `theme`.
      operationId: crane_figure
      parameters:
      - name: file
        in: path
        description: 'The chart and the format: position, sway, control or switching, .svg or .png'
        required: true
        schema:
          type: string
          description: The chart and the image format
          enum:
          - position.svg
          - position.png
          - sway.svg
          - sway.png
          - control.svg
          - control.png
          - switching.svg
          - switching.png
      - name: x_target
        in: query
        description: 'The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 10.0
      - name: a_max
        in: query
        description: The trolley's acceleration bound a_max (m/s²), > 0.
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: length
        in: query
        description: 'The rope length L (m), > 0: the pendulum''s frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L. Absent: omega is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 5.0
      - name: omega
        in: query
        description: 'The pendulum''s frequency ω (rad/s), > 0. Give length or omega, not both. Absent: length is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: width
        in: query
        description: Width of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 800
          maximum: 4096
          minimum: 16
      - name: height
        in: query
        description: Height of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 500
          maximum: 4096
          minimum: 16
      - name: theme
        in: query
        description: 'light or dark: the page''s palette in either colour scheme.'
        required: false
        schema:
          type: string
          default: light
          enum:
          - light
          - dark
      responses:
        '200':
          description: The figure
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No figure of that name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, an answer too large to represent or to draw, or the switching figure of an answer with no certificate (a velocity or acceleration limit active, or the start at the target)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Every PNG renderer is busy (Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /crane/solve:
    get:
      tags:
      - crane
      summary: Swing-free crane move by query string.
      description: |-
        The least-time move of a trolley (p'' = u, |u| ≤ a_max) carrying a pendulum load
        (q'' + ω²·q = −u) from rest to rest at x_target with no sway left: three switches
        (one where the plain move leaves no sway), with the plain bang-bang move and the
        ZV-shaped move beside it.
      operationId: crane_solve_get
      parameters:
      - name: x_target
        in: query
        description: 'The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 10.0
      - name: a_max
        in: query
        description: The trolley's acceleration bound a_max (m/s²), > 0.
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: length
        in: query
        description: 'The rope length L (m), > 0: the pendulum''s frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L. Absent: omega is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 5.0
      - name: omega
        in: query
        description: 'The pendulum''s frequency ω (rad/s), > 0. Give length or omega, not both. Absent: length is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The solution
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CraneSolution'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter (x_target 0; both or neither of length and omega)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - crane
      summary: Swing-free crane move by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: crane_solve_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CraneSolveRequest'
        required: true
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CraneSolution'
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
          description: Missing, mistyped or out-of-range parameter (x_target 0; both or neither of length and omega)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /crane/trajectory:
    get:
      tags:
      - crane
      summary: Swing-free crane trajectory by query string.
      description: |-
        Samples of p, v, q, w and u (and theta = q/L when length is given) over
        [0, t_final], every switch instant included, and the solution; in JSON also the
        plain bang-bang move's samples and the swing it leaves (`bang_bang`); or CSV with
        `format=csv`.
      operationId: crane_trajectory_get
      parameters:
      - name: x_target
        in: query
        description: 'The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 10.0
      - name: a_max
        in: query
        description: The trolley's acceleration bound a_max (m/s²), > 0.
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: length
        in: query
        description: 'The rope length L (m), > 0: the pendulum''s frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L. Absent: omega is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 5.0
      - name: omega
        in: query
        description: 'The pendulum''s frequency ω (rad/s), > 0. Give length or omega, not both. Absent: length is given instead; exactly one of length and omega is required.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: samples
        in: query
        description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: json, or csv (header t,p,v,q,w,u, and theta when length is given; one row per sample).
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - csv
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The sampled move
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CraneTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,p,v,q,w,u
                0,0,0,0,0,1
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter (x_target 0; both or neither of length and omega)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - crane
      summary: Swing-free crane trajectory by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: crane_trajectory_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CraneTrajectoryRequest'
        required: true
      responses:
        '200':
          description: The sampled move
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CraneTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,p,v,q,w,u
                0,0,0,0,0,1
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
          description: Missing, mistyped or out-of-range parameter (x_target 0; both or neither of length and omega)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise:
    post:
      tags:
      - exercises
      summary: Create an exercise.
      description: |-
        Checks a definition (each fault a 4xx naming its field, such as `ranges.x0`) and
        answers its code, with the play page's address, an iframe snippet and the SCORM
        package's address. A definition whose ranges give only degenerate problems is refused.
      operationId: create
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ExerciseDefinition'
            example:
              ask:
              - first_control
              - t_switch
              - t_final
              fixed:
                u_max: 2
              model: double
              ranges:
                v0:
                - -5
                - 5
                x0:
                - -10
                - 10
              step: 0.5
              title: Stop the cart
              tolerance: 0.01
        required: true
      responses:
        '200':
          description: The exercise
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CreatedBody'
        '400':
          description: Malformed JSON, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 64 KiB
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise/check:
    post:
      tags:
      - exercises
      summary: Check answers.
      description: |-
        Checks each asked part exactly: a number within the exercise's relative tolerance,
        a count equal, a sign the same, a point within the tolerance on each coordinate
        (relative to the larger of its own magnitude and the start's). Each part says why,
        and the answer carries a signed receipt of the score.
      operationId: check_answers
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ExerciseAnswers'
            example:
              answers:
                first_control: +
                t_final: 3.5
                t_switch: 1.2
              e: 1.WyJkb3VibGUiLFswLDEsMl0seyJ2MCI6Wy01LjAsNS4wXSwieDAiOlstMTAuMCwxMC4wXX0seyJ1X21heCI6Mi4wfSwwLjUsMC4wMSwiU3RvcCB0aGUgY2FydCJd
              seed: 7
        required: true
      responses:
        '200':
          description: The checked answers
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CheckedBody'
        '400':
          description: Malformed JSON, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 64 KiB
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise/models:
    get:
      tags:
      - exercises
      summary: The models and their parts.
      description: |-
        Every model that takes exercises, the parts a definition may ask of it, and its
        solve operation, whose parameters a definition ranges or fixes.
      operationId: models
      responses:
        '200':
          description: The models
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                type: array
                items:
                  $ref: '#/components/schemas/ExerciseModelBody'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise/problem:
    get:
      tags:
      - exercises
      summary: A student's problem.
      description: |-
        The problem of one seed (or of one learner's id, hashed to a seed): the parameters,
        on the definition's grid inside its ranges, and the parts asked. The same code and
        seed always give the same problem; nothing in it gives the answer away.
      operationId: problem
      parameters:
      - name: e
        in: query
        description: 'The exercise''s code, as POST /exercise gave it. Absent: session is given instead.'
        required: false
        schema:
          type: string
          maxLength: 2048
        example: 1.WyJkb3VibGUiLFswLDEsMl0seyJ2MCI6Wy01LjAsNS4wXSwieDAiOlstMTAuMCwxMC4wXX0seyJ1X21heCI6Mi4wfSwwLjUsMC4wMSwiU3RvcCB0aGUgY2FydCJd
      - name: seed
        in: query
        description: 'The problem''s seed: the same code and seed give the same problem. Absent: learner is given instead; exactly one of seed and learner is required.'
        required: false
        schema:
          type: integer
          maximum: 4294967295
          minimum: 0
        example: 7
      - name: learner
        in: query
        description: 'A learner''s id (a learning platform''s student id), hashed stably to their seed. Absent: seed is given instead; exactly one of seed and learner is required.'
        required: false
        schema:
          type: string
          maxLength: 200
      - name: session
        in: query
        description: 'An LTI launch''s session token (the play page''s `bangbang-session` meta tag): the exercise and the learner, in place of e, seed and learner. Absent: e with seed or learner are given instead.'
        required: false
        schema:
          type: string
          maxLength: 2048
      responses:
        '200':
          description: The problem
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ProblemBodyOut'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise/scorm.zip:
    get:
      tags:
      - exercises
      summary: The SCORM 1.2 package.
      description: |-
        A zip a learning platform imports as it is: `imsmanifest.xml` (one SCO), `index.html`
        and `scorm.js`. The page frames this server's play page with `learner` set to the
        platform's `cmi.core.student_id`, so each student gets their own problem, and reports
        the score (`cmi.core.score.raw`, `min`, `max`, and `cmi.core.lesson_status` `passed` at
        full marks, else `failed`). The server's address is `--public-url`, or the request's.
      operationId: scorm_zip
      parameters:
      - name: e
        in: query
        description: 'The exercise''s code, as POST /exercise gave it. Absent: session is given instead.'
        required: false
        schema:
          type: string
          maxLength: 2048
        example: 1.WyJkb3VibGUiLFswLDEsMl0seyJ2MCI6Wy01LjAsNS4wXSwieDAiOlstMTAuMCwxMC4wXX0seyJ1X21heCI6Mi4wfSwwLjUsMC4wMSwiU3RvcCB0aGUgY2FydCJd
      responses:
        '200':
          description: The package
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/zip:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /exercise/verify:
    post:
      tags:
      - exercises
      summary: Verify a receipt.
      description: |-
        Whether this server (or one sharing its `--secret`) signed the receipt, unaltered;
        with its claims when it did. A forged or altered receipt is `{"valid": false}`.
      operationId: verify
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ExerciseReceipt'
            example:
              receipt: eyJhbGciOiJIUzI1NiIsInR5cCI6IkpXVCJ9.e30.c2lnbmF0dXJl
        required: true
      responses:
        '200':
          description: Whether it is genuine
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/VerifiedBody'
        '400':
          description: Malformed JSON, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 64 KiB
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /field:
    get:
      tags:
      - solver
      summary: Time-to-go field by query string.
      description: |-
        The minimum time to the target from every node of a grid of starts (x from x_from
        to x_to in nx points, v from v_from to v_to in nv points; at most 250000 nodes),
        with the problem parameters of /solve (x0 and v0 optional: given together, they
        mark a start). Each value is the t_final of /solve from that node, exactly.

        The isochrones are computed exactly, not contoured: the level set {T = t} is the
        set of starts whose optimal path reaches the target in time t, built by running the
        optimal paths (push then brake, possibly coasting at a velocity limit, braking first
        from beyond a limit, and the mirror images) backward from the target for a total
        time t. Each is a chain of parabolic arcs, sent as points ordered along the closed
        curve, every corner among them, the first point repeated at the end; none is
        clipped to the grid. Toward a moving target (v_target ≠ 0) the time-to-go jumps
        across the part of the switching curve where starts just beside it must loop round,
        so {T = t} is not closed: the curve sent is then the boundary of the starts that
        arrive within t, the level set closed by that stretch of the switching curve
        (through the target itself when it reaches it), where the time-to-go is less than
        t on the curve and jumps past t just beside it.
      operationId: field_get
      parameters:
      - name: x0
        in: query
        description: 'A start to mark (m): with v0, the answer adds its time-to-go (start) and the default levels add its level. Absent: no start; x0 and v0 go together.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 8.0
      - name: v0
        in: query
        description: 'The start''s velocity (m/s), with x0. Absent: no start; x0 and v0 go together.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2.0
      - name: u_max
        in: query
        description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: u_min
        in: query
        description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_target
        in: query
        description: Target position (m).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_target
        in: query
        description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_max
        in: query
        description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_from
        in: query
        description: The grid's first position (m); the default is the page's range of x0.
        required: false
        schema:
          type: number
          format: double
          default: -10.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: x_to
        in: query
        description: The grid's last position (m), greater than x_from.
        required: false
        schema:
          type: number
          format: double
          default: 10.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_from
        in: query
        description: The grid's first velocity (m/s); the default is the page's range of v0.
        required: false
        schema:
          type: number
          format: double
          default: -5.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_to
        in: query
        description: The grid's last velocity (m/s), greater than v_from.
        required: false
        schema:
          type: number
          format: double
          default: 5.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: nx
        in: query
        description: Grid points along x, both ends included; nx·nv is at most 250000.
        required: false
        schema:
          type: integer
          default: 101
          maximum: 1001
          minimum: 2
      - name: nv
        in: query
        description: Grid points along v, both ends included; nx·nv is at most 250000.
        required: false
        schema:
          type: integer
          default: 101
          maximum: 1001
          minimum: 2
      - name: isochrones
        in: query
        description: 'The levels of time-to-go to draw (s): comma-separated in a query (isochrones=1,2.5,4; empty for none), an array in JSON. Absent: up to 8 round levels up to the largest time-to-go at the grid''s corners, and the start''s level when x0 and v0 are given.'
        required: false
        schema:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          maxItems: 32
        style: form
        explode: false
      responses:
        '200':
          description: The time-to-go over the grid and its isochrones
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Field'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or a grid of more than 250000 nodes
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - solver
      summary: Time-to-go field by JSON body.
      description: |-
        Same parameters and rules as the GET form, as one JSON object (isochrones as an
        array of numbers).
      operationId: field_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FieldRequest'
        required: true
      responses:
        '200':
          description: The time-to-go over the grid and its isochrones
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Field'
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
          description: Missing, mistyped or out-of-range parameter, or a grid of more than 250000 nodes
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /figure/{file}:
    get:
      tags:
      - figures
      summary: A chart of the double integrator's solution, as SVG or PNG.
      description: |-
        `phase` (the phase plane with the switching curve, the path, the start, the switch
        and the target), `motion` (x(t) and v(t)) or `control` (u(t)), drawn exactly from
        the solution's arcs (a parabola is one SVG `Q`), with the headline numbers in its
        title. The parameters are `/solve`'s, with the image's `width`, `height` and `theme`.
      operationId: figure
      parameters:
      - name: file
        in: path
        description: 'The chart and the format: phase, motion, control or switching, .svg or .png'
        required: true
        schema:
          type: string
          description: The chart and the image format
          enum:
          - phase.svg
          - phase.png
          - motion.svg
          - motion.png
          - control.svg
          - control.png
          - switching.svg
          - switching.png
      - name: x0
        in: query
        description: Initial position x0 (m).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2.0
      - name: u_max
        in: query
        description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: u_min
        in: query
        description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_target
        in: query
        description: Target position (m).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_target
        in: query
        description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_max
        in: query
        description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: width
        in: query
        description: Width of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 800
          maximum: 4096
          minimum: 16
      - name: height
        in: query
        description: Height of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 500
          maximum: 4096
          minimum: 16
      - name: theme
        in: query
        description: 'light or dark: the page''s palette in either colour scheme.'
        required: false
        schema:
          type: string
          default: light
          enum:
          - light
          - dark
      responses:
        '200':
          description: The figure
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No figure of that name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, an answer too large to represent or to draw, or the switching figure of an answer with no certificate (a velocity or acceleration limit active, or the start at the target)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Every PNG renderer is busy (Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /jerk/figure/{file}:
    get:
      tags:
      - figures
      summary: A chart of the jerk-limited solution, as SVG or PNG.
      description: |-
        `phase` (the (v, a) plane), `motion` (x(t) and v(t): a cubic is one SVG `C`),
        `acceleration` (a(t)), `control` (the jerk j(t)) or `compare` (a(t) beside the
        double integrator's bang-bang u(t) for the same move, with u_max the acceleration
        limit or the S-curve's peak). The parameters are `/jerk/solve`'s, with the image's
        `width`, `height` and `theme`.
      operationId: jerk_figure
      parameters:
      - name: file
        in: path
        description: 'The chart and the format: phase, motion, acceleration, control, compare or switching, .svg or .png'
        required: true
        schema:
          type: string
          description: The chart and the image format
          enum:
          - phase.svg
          - phase.png
          - motion.svg
          - motion.png
          - acceleration.svg
          - acceleration.png
          - control.svg
          - control.png
          - compare.svg
          - compare.png
          - switching.svg
          - switching.png
      - name: x0
        in: query
        description: Initial position x0 (m).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: a0
        in: query
        description: Initial acceleration a0 (m/s²).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: x_target
        in: query
        description: 'Target position (m): the move ends there at rest (v = a = 0).'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no acceleration limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: width
        in: query
        description: Width of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 800
          maximum: 4096
          minimum: 16
      - name: height
        in: query
        description: Height of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 500
          maximum: 4096
          minimum: 16
      - name: theme
        in: query
        description: 'light or dark: the page''s palette in either colour scheme.'
        required: false
        schema:
          type: string
          default: light
          enum:
          - light
          - dark
      responses:
        '200':
          description: The figure
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No figure of that name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, an answer too large to represent or to draw, or the switching figure of an answer with no certificate (a velocity or acceleration limit active, or the start at the target)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Every PNG renderer is busy (Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /jerk/solve:
    get:
      tags:
      - jerk
      summary: Jerk-limited solve by query string.
      description: |-
        The time-optimal motion of x''' = j, |j| ≤ j_max, optionally |a| ≤ a_max and
        |v| ≤ v_max, from (x0, v0, a0) to rest at x_target: the constant-jerk arcs (at most
        two switches without limits; the 7-segment S-curve from rest with limits), the
        switch instants, the final time.
      operationId: jerk_solve_get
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
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: a0
        in: query
        description: Initial acceleration a0 (m/s²).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: x_target
        in: query
        description: 'Target position (m): the move ends there at rest (v = a = 0).'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no acceleration limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The solution
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JerkSolution'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or an answer too large to represent
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - jerk
      summary: Jerk-limited solve by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: jerk_solve_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/JerkSolveRequest'
        required: true
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JerkSolution'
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
          description: Missing, mistyped or out-of-range parameter, or an answer too large to represent
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /jerk/trajectory:
    get:
      tags:
      - jerk
      summary: Jerk-limited trajectory by query string.
      description: |-
        Samples of x, v, a and j over [0, t_final] (every switch instant included) and the
        solution; or CSV with `format=csv`.
      operationId: jerk_trajectory_get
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
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: a0
        in: query
        description: Initial acceleration a0 (m/s²).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: j_max
        in: query
        description: 'Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: x_target
        in: query
        description: 'Target position (m): the move ends there at rest (v = a = 0).'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: a_max
        in: query
        description: 'Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no acceleration limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: v_max
        in: query
        description: 'Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 2.0
      - name: samples
        in: query
        description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: json, or csv (header t,x,v,a,j, one row per sample).
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - csv
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The sampled trajectory
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JerkTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,a,j
                0,-1,0,0,2
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or an answer too large to represent
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - jerk
      summary: Jerk-limited trajectory by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: jerk_trajectory_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/JerkTrajectoryRequest'
        required: true
      responses:
        '200':
          description: The sampled trajectory
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JerkTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,a,j
                0,-1,0,0,2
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
          description: Missing, mistyped or out-of-range parameter, or an answer too large to represent
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /oembed:
    get:
      tags:
      - embedding
      summary: oEmbed for a page.
      description: |-
        How to embed a page of this server: an `<iframe>` of `/embed` with the same query
        parameters (oEmbed 1.0, `rich`), and a thumbnail, the page's phase plane as a PNG.
        `format=xml` answers the same fields as oEmbed's XML. A `url` that is not this
        server's `/` or `/embed` is 404, as oEmbed says.
      operationId: oembed
      parameters:
      - name: url
        in: query
        description: The address of this server's page (`/`) or embed (`/embed`), with its query parameters.
        required: true
        schema:
          type: string
          maxLength: 4096
      - name: format
        in: query
        description: json or xml, as oEmbed 1.0 describes them.
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - xml
      - name: maxwidth
        in: query
        description: 'The widest embed the consumer can show (px). Absent: 800.'
        required: false
        schema:
          type: integer
          maximum: 100000
          minimum: 1
      - name: maxheight
        in: query
        description: 'The tallest embed the consumer can show (px). Absent: 600.'
        required: false
        schema:
          type: integer
          maximum: 100000
          minimum: 1
      responses:
        '200':
          description: The embed
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Oembed'
            text/xml:
              schema:
                type: string
              example: |
                <?xml version="1.0" encoding="utf-8" standalone="yes"?>
                <oembed>
                  <type>rich</type>
                  <version>1.0</version>
                </oembed>
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: The url is not a page of this server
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /oscillator/figure/{file}:
    get:
      tags:
      - figures
      summary: A chart of the harmonic oscillator's solution, as SVG or PNG.
      description: |-
        `phase` (the (x, v/ω) plane: the switching curve's semicircles and the path's
        circle arcs, each one SVG `A`), `motion` (x(t) and v(t)) or `control` (u(t)). The
        parameters are `/oscillator/solve`'s, with the image's `width`, `height` and
        `theme`; a start needing more than 1000 switches is refused (422 naming x0).
      operationId: oscillator_figure
      parameters:
      - name: file
        in: path
        description: 'The chart and the format: phase, motion, control or switching, .svg or .png'
        required: true
        schema:
          type: string
          description: The chart and the image format
          enum:
          - phase.svg
          - phase.png
          - motion.svg
          - motion.png
          - control.svg
          - control.png
          - switching.svg
          - switching.png
      - name: x0
        in: query
        description: Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 5.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: omega
        in: query
        description: 'Natural frequency ω (rad/s), > 0: the system is x'''' + ω²·x = u.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: u_max
        in: query
        description: 'Control bound u_max (m/s²), > 0: |u| ≤ u_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: width
        in: query
        description: Width of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 800
          maximum: 4096
          minimum: 16
      - name: height
        in: query
        description: Height of the image in px, 16 … 4096.
        required: false
        schema:
          type: integer
          default: 500
          maximum: 4096
          minimum: 16
      - name: theme
        in: query
        description: 'light or dark: the page''s palette in either colour scheme.'
        required: false
        schema:
          type: string
          default: light
          enum:
          - light
          - dark
      responses:
        '200':
          description: The figure
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: array
                items:
                  type: integer
                  format: int32
                  minimum: 0
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: No figure of that name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, an answer too large to represent or to draw, or the switching figure of an answer with no certificate (a velocity or acceleration limit active, or the start at the target)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Every PNG renderer is busy (Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /oscillator/solve:
    get:
      tags:
      - oscillator
      summary: Harmonic oscillator solve by query string.
      description: |-
        The time-optimal control of x'' + ω²·x = u, |u| ≤ u_max, from (x0, v0) to rest at
        the origin: arcs of ±u_max whose switches are π/ω apart, as many as the start is far
        from rest; the switch instants; the final time; with curve=true the switching curve.
      operationId: oscillator_solve_get
      parameters:
      - name: x0
        in: query
        description: Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 5.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: omega
        in: query
        description: 'Natural frequency ω (rad/s), > 0: the system is x'''' + ω²·x = u.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: u_max
        in: query
        description: 'Control bound u_max (m/s²), > 0: |u| ≤ u_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: curve
        in: query
        description: 'Add the switching curve: its semicircles in the (x, v/ω) plane, far enough to cover the start.'
        required: false
        schema:
          type: boolean
          default: false
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The solution
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/OscillatorSolution'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or a start needing more than 100000 switches (naming x0)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - oscillator
      summary: Harmonic oscillator solve by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: oscillator_solve_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/OscillatorSolveRequest'
        required: true
      responses:
        '200':
          description: The solution
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/OscillatorSolution'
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
          description: Missing, mistyped or out-of-range parameter, or a start needing more than 100000 switches (naming x0)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /oscillator/trajectory:
    get:
      tags:
      - oscillator
      summary: Harmonic oscillator trajectory by query string.
      description: |-
        Samples of x, v and u over [0, t_final] (every switch instant included) and the
        solution; or CSV with `format=csv`.
      operationId: oscillator_trajectory_get
      parameters:
      - name: x0
        in: query
        description: Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 5.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 0.0
      - name: omega
        in: query
        description: 'Natural frequency ω (rad/s), > 0: the system is x'''' + ω²·x = u.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: u_max
        in: query
        description: 'Control bound u_max (m/s²), > 0: |u| ≤ u_max.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 1.0
      - name: samples
        in: query
        description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: json, or csv (header t,x,v,u, one row per sample).
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - csv
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The sampled trajectory
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/OscillatorTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,u
                0,2,0,1
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or a start needing more than 100000 switches (naming x0)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - oscillator
      summary: Harmonic oscillator trajectory by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: oscillator_trajectory_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/OscillatorTrajectoryRequest'
        required: true
      responses:
        '200':
          description: The sampled trajectory
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/OscillatorTrajectory'
            text/csv:
              schema:
                type: string
              example: |
                t,x,v,u
                0,2,0,1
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
          description: Missing, mistyped or out-of-range parameter, or a start needing more than 100000 switches (naming x0)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /simulate:
    get:
      tags:
      - simulation
      summary: Simulate by query string.
      description: |-
        A fixed-step simulation of ẍ = gain·u + disturbance − viscous·v − coulomb·sign(v)
        under the chosen controller, sampled every sample_period with a zero-order hold,
        optionally with measurement noise and delay and a rate-limited actuator; the
        trajectory downsampled to `samples` points and metrics on the full resolution.
      operationId: simulate_get
      parameters:
      - name: x0
        in: query
        description: Initial position x0 (m).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000
          minimum: -1000
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000
          minimum: -1000
        example: 2.0
      - name: u_max
        in: query
        description: 'The actuator bound the controller assumes (m/s²): commands lie in [−u_max, u_max].'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000
          minimum: 0.001
        example: 3.0
      - name: x_target
        in: query
        description: 'Target position (m): the plant is translation-invariant, so the run is the one to the origin shifted by x_target.'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000
          minimum: -1000
      - name: controller
        in: query
        description: 'The controller driving the plant: open_loop (the ideal schedule of /solve, played blind), switching_curve (u = −u_max·sign(σ), sampled and held), boundary_layer (u = −u_max·sat(σ/width) with damping), hybrid (the switching law, then critically damped linear feedback within handover_radius), fhan (Han''s discrete time-optimal synthesis).'
        required: false
        schema:
          type: string
          default: switching_curve
          enum:
          - open_loop
          - switching_curve
          - boundary_layer
          - hybrid
          - fhan
      - name: sample_period
        in: query
        description: Controller sampling period h (s); the command is held between samples.
        required: false
        schema:
          type: number
          format: double
          default: 0.001
          maximum: 1
          minimum: 0.00001
      - name: gain
        in: query
        description: 'Actual / assumed authority: the plant receives gain·u.'
        required: false
        schema:
          type: number
          format: double
          default: 1.0
          maximum: 10
          minimum: 0
      - name: disturbance
        in: query
        description: Constant acceleration acting on the plant (m/s²).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000
          minimum: -1000
      - name: viscous
        in: query
        description: Viscous friction c in −c·v (1/s).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000
          minimum: 0
      - name: coulomb
        in: query
        description: 'Coulomb friction μ in −μ·sign(v), also the static friction: at rest the mass sticks while |gain·u + disturbance| ≤ μ (m/s²).'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000
          minimum: 0
      - name: delay
        in: query
        description: Measurement delay (s), rounded to whole sample periods.
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1
          minimum: 0
      - name: noise_std
        in: query
        description: Standard deviation of the Gaussian noise added to the measured x and v.
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000
          minimum: 0
      - name: seed
        in: query
        description: 'Seed of the noise: the same seed gives the same run.'
        required: false
        schema:
          type: integer
          default: 0
          maximum: 9007199254740991
          minimum: 0
      - name: rate_limit
        in: query
        description: 'Largest |du/dt| of the applied control (m/s³). The applied control starts from 0. Absent: no limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000
          minimum: 0.001
        example: 30.0
      - name: duration
        in: query
        description: 'Simulated time (s). Absent: min(2·t_final + 2, 60) with t_final the ideal one.'
        required: false
        schema:
          type: number
          format: double
          maximum: 60
          minimum: 0.001
      - name: tolerance
        in: query
        description: Radius of the goal region √(x² + v²) ≤ tolerance, for settle_time.
        required: false
        schema:
          type: number
          format: double
          default: 0.01
          maximum: 1000
          minimum: 1.0e-6
      - name: samples
        in: query
        description: Output points, evenly spaced over the duration, both ends included.
        required: false
        schema:
          type: integer
          default: 1000
          maximum: 10000
          minimum: 2
      - name: width
        in: query
        description: Boundary-layer width in σ units (m); used by boundary_layer only.
        required: false
        schema:
          type: number
          format: double
          default: 0.05
          maximum: 1000
          minimum: 1.0e-6
      - name: handover_radius
        in: query
        description: Hand-over radius in the (x, v) plane; used by hybrid only.
        required: false
        schema:
          type: number
          format: double
          default: 0.1
          maximum: 1000
          minimum: 1.0e-6
      responses:
        '200':
          description: The simulation
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Simulation'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
        '400':
          description: Malformed query, duplicate or unknown parameter
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: Missing, mistyped or out-of-range parameter, or too many steps (2000000; 250000 with friction)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the simulation took too long; retry later
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
    post:
      tags:
      - simulation
      summary: Simulate by JSON body.
      description: Same parameters and rules as the GET form, as one JSON object.
      operationId: simulate_post
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SimulateRequest'
        required: true
      responses:
        '200':
          description: The simulation
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Simulation'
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
          description: Missing, mistyped or out-of-range parameter, or too many steps (2000000; 250000 with friction)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the simulation took too long; retry later
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /solve:
    get:
      tags:
      - solver
      summary: Solve by query string.
      description: |-
        The time-optimal solution from (x0, v0) to (x_target, v_target) under
        u_min ≤ u ≤ u_max, optionally v_min ≤ v ≤ v_max: the arcs (bang-bang, or
        bang-coast-bang at a velocity limit, after braking into the limits when the start
        is outside them), the switch instants, the final time.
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
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2.0
      - name: u_max
        in: query
        description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: u_min
        in: query
        description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_target
        in: query
        description: Target position (m).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_target
        in: query
        description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_max
        in: query
        description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: curve
        in: query
        description: Also answer the switching curve through the target as arcs (switching_curve), for drawing it.
        required: false
        schema:
          type: boolean
          default: false
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The solution
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Solution'
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /solve/batch:
    post:
      tags:
      - solver
      summary: Solve many.
      description: |-
        Each item is one `POST /solve` body, read by the same rules, and is answered with
        what `/solve` answers for it (`ok: true` and the `solution`) or the problem it has
        (`ok: false` and the `error`, status included); an item's problem does not fail
        the batch. At most 10,000 items. Send `{"items": [...]}` as `application/json`, or
        one item per line as `application/x-ndjson` (blank lines are skipped; a line that
        is not JSON is an item with a problem). With `Accept: application/x-ndjson` the
        answer is one result per line, without the `errors` count.
      operationId: solve_batch
      requestBody:
        description: '`{"items": [...]}`, or one item per line as NDJSON'
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/BatchRequest'
          application/x-ndjson:
            schema:
              $ref: '#/components/schemas/BatchItem'
        required: true
      responses:
        '200':
          description: 'One result per item, in order: `{"results": [...], "errors": n}`, or with `Accept: application/x-ndjson` one result per line'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/BatchAnswer'
            application/x-ndjson:
              schema:
                $ref: '#/components/schemas/BatchResult'
        '400':
          description: Malformed body, or an unknown or duplicate top-level name
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Body larger than 4 MiB
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: Body sent neither as application/json nor as application/x-ndjson
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: '`items` missing, not a list, or longer than 10,000'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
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
        Samples of x, v and u over [0, t_final] (every switch instant included), the
        solution, and points of the switching curve through the target; or CSV with
        `format=csv`.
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
        example: 8.0
      - name: v0
        in: query
        description: Initial velocity v0 (m/s).
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: -1000000000000
        example: 2.0
      - name: u_max
        in: query
        description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
        required: true
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
        example: 3.0
      - name: u_min
        in: query
        description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: x_target
        in: query
        description: Target position (m).
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_target
        in: query
        description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
        required: false
        schema:
          type: number
          format: double
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      - name: v_max
        in: query
        description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1.0e-12
      - name: v_min
        in: query
        description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
        required: false
        schema:
          type: number
          format: double
          maximum: -1.0e-12
          minimum: -1000000000000
      - name: samples
        in: query
        description: Number of evenly spaced samples over [0, t_final]; every arc boundary (the switch instants) is added when it is not one of them.
        required: false
        schema:
          type: integer
          default: 200
          maximum: 10000
          minimum: 2
      - name: format
        in: query
        description: json, or csv (header t,x,v,u, one row per sample).
        required: false
        schema:
          type: string
          default: json
          enum:
          - json
          - csv
      - name: certificate
        in: query
        description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
        required: false
        schema:
          type: boolean
          default: false
      responses:
        '200':
          description: The sampled trajectory
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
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
        '304':
          description: 'Not Modified: `If-None-Match` lists this answer''s current ETag; no body'
          headers:
            Cache-Control:
              schema:
                type: string
              description: '`public, max-age=N`, N the server''s `--cache-max-age` (a day unless configured), or `no-cache` when that is 0'
            ETag:
              schema:
                type: string
              description: 'A strong tag of this answer: the XXH3-128 hash of its uncompressed body, in hex, quoted; with `-br` or `-gzip` inside the quotes when the body is so encoded. Send it back in `If-None-Match` to be answered 304 while the answer is unchanged.'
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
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
        '429':
          description: Too many requests from this client address; only when the server runs with --rate-limit
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: The server is at capacity or the request took too long; retry later
          headers:
            Retry-After:
              schema:
                type: integer
                minimum: 1
              description: Seconds to wait before retrying
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
components:
  schemas:
    ArcBody:
      type: object
      description: |-
        One constant-control piece: x(t) = x_start + v_start·τ + u·τ²/2,
        v(t) = v_start + u·τ, τ = t − t_start.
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
          description: 'The control on this arc (m/s²): u_max, u_min, or 0 while coasting at a limit.'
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
    AxesSolution:
      type: object
      description: The many-axes answer.
      required:
      - order
      - synchronization
      - reason
      - t_final
      - limiting_axis
      - axes
      properties:
        axes:
          type: array
          items:
            $ref: '#/components/schemas/AxisBody'
          description: One entry per axis, in the request's order.
        limiting_axis:
          type: integer
          description: The axis (from 1) whose least time, blocked span or limit sets t_final.
          maximum: 16
          minimum: 1
        order:
          type: integer
          format: int32
          description: '2 (no j_max: every axis a double integrator) or 3 (j_max on every axis).'
          maximum: 3
          minimum: 2
        reason:
          type:
          - string
          - 'null'
          description: Why phase synchronization fell back to time; null otherwise.
        synchronization:
          type: string
          description: |-
            The synchronization used: the one asked for, or time when phase was asked and
            the start or target does not allow a straight line.
          example: time
        t_final:
          type: number
          format: double
          description: 'When the last axis arrives (s): with time or phase every axis arrives then.'
    AxesSolveRequest:
      type: object
      required:
      - axes
      properties:
        axes:
          type: array
          items:
            type: object
            required:
            - x0
            - x_target
            properties:
              a0:
                type: number
                format: double
                description: 'The axis''s start acceleration (m/s²): third order only, and 0 in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              a_max:
                type: number
                format: double
                description: 'Acceleration limit a_max (m/s²), > 0: the control''s bound in second order (required there), a limit in third. Absent: no acceleration limit (third order only).'
                examples:
                - 2.0
                maximum: 1000000000000
                minimum: 1.0e-12
              a_min:
                type: number
                format: double
                description: 'Lower acceleration limit a_min (m/s²), < 0. Absent: −a_max.'
                maximum: -1.0e-12
                minimum: -1000000000000
              a_target:
                type: number
                format: double
                description: 'The axis''s acceleration at the target (m/s²): third order only, and 0 in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              j_max:
                type: number
                format: double
                description: 'Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order. Absent: second order (the acceleration is the control).'
                examples:
                - 5.0
                maximum: 1000000000000
                minimum: 1.0e-12
              v0:
                type: number
                format: double
                description: 'The axis''s start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              v_max:
                type: number
                format: double
                description: 'Velocity limit v_max (m/s), > 0. Absent: no velocity limit.'
                examples:
                - 1.0
                maximum: 1000000000000
                minimum: 1.0e-12
              v_min:
                type: number
                format: double
                description: 'Lower velocity limit v_min (m/s), < 0. Absent: −v_max.'
                maximum: -1.0e-12
                minimum: -1000000000000
              v_target:
                type: number
                format: double
                description: 'The axis''s velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              x0:
                type: number
                format: double
                description: The axis's start position (m).
                examples:
                - 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              x_target:
                type: number
                format: double
                description: The axis's target position (m).
                examples:
                - 3.0
                maximum: 1000000000000
                minimum: -1000000000000
            additionalProperties: false
          description: The axes, from 1 to 16, each its start, target and limits.
          maxItems: 16
          minItems: 1
        duration:
          type: number
          format: double
          description: 'A duration for the move (s), at least its least one and outside every axis''s blocked spans: every axis then arrives exactly then (time or phase). Absent: the least time.'
          maximum: 1000000000000
          minimum: 1.0e-12
        synchronization:
          type: string
          description: 'time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start''s and target''s velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.'
          default: time
          enum:
          - time
          - phase
          - none
      additionalProperties: false
    AxesTrajectory:
      type: object
      description: 'A sampled many-axes move: the solution, `t` (s, from 0 to t_final, every arc boundary of every axis included) and, for each axis k from 1, its columns `x_k` (m), `v_k` (m/s) and `a_k` (m/s²). An axis that arrives before t_final continues at its target velocity.'
      required:
      - solution
      - t
      properties:
        a_1:
          type: array
          items:
            type: number
        solution:
          $ref: '#/components/schemas/AxesSolution'
        t:
          type: array
          items:
            type: number
        v_1:
          type: array
          items:
            type: number
        x_1:
          type: array
          items:
            type: number
      additionalProperties:
        type: array
        items:
          type: number
    AxesTrajectoryRequest:
      type: object
      required:
      - axes
      properties:
        axes:
          type: array
          items:
            type: object
            required:
            - x0
            - x_target
            properties:
              a0:
                type: number
                format: double
                description: 'The axis''s start acceleration (m/s²): third order only, and 0 in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              a_max:
                type: number
                format: double
                description: 'Acceleration limit a_max (m/s²), > 0: the control''s bound in second order (required there), a limit in third. Absent: no acceleration limit (third order only).'
                examples:
                - 2.0
                maximum: 1000000000000
                minimum: 1.0e-12
              a_min:
                type: number
                format: double
                description: 'Lower acceleration limit a_min (m/s²), < 0. Absent: −a_max.'
                maximum: -1.0e-12
                minimum: -1000000000000
              a_target:
                type: number
                format: double
                description: 'The axis''s acceleration at the target (m/s²): third order only, and 0 in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              j_max:
                type: number
                format: double
                description: 'Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order. Absent: second order (the acceleration is the control).'
                examples:
                - 5.0
                maximum: 1000000000000
                minimum: 1.0e-12
              v0:
                type: number
                format: double
                description: 'The axis''s start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              v_max:
                type: number
                format: double
                description: 'Velocity limit v_max (m/s), > 0. Absent: no velocity limit.'
                examples:
                - 1.0
                maximum: 1000000000000
                minimum: 1.0e-12
              v_min:
                type: number
                format: double
                description: 'Lower velocity limit v_min (m/s), < 0. Absent: −v_max.'
                maximum: -1.0e-12
                minimum: -1000000000000
              v_target:
                type: number
                format: double
                description: 'The axis''s velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version.'
                default: 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              x0:
                type: number
                format: double
                description: The axis's start position (m).
                examples:
                - 0.0
                maximum: 1000000000000
                minimum: -1000000000000
              x_target:
                type: number
                format: double
                description: The axis's target position (m).
                examples:
                - 3.0
                maximum: 1000000000000
                minimum: -1000000000000
            additionalProperties: false
          description: The axes, from 1 to 16, each its start, target and limits.
          maxItems: 16
          minItems: 1
        duration:
          type: number
          format: double
          description: 'A duration for the move (s), at least its least one and outside every axis''s blocked spans: every axis then arrives exactly then (time or phase). Absent: the least time.'
          maximum: 1000000000000
          minimum: 1.0e-12
        format:
          type: string
          description: json, or csv (header t,x_1,v_1,a_1,x_2,…, one row per sample).
          default: json
          enum:
          - json
          - csv
        samples:
          type: integer
          description: Number of evenly spaced samples over [0, t_final]; every arc boundary of every axis is added exactly when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        synchronization:
          type: string
          description: 'time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start''s and target''s velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.'
          default: time
          enum:
          - time
          - phase
          - none
      additionalProperties: false
    AxisArcBody:
      oneOf:
      - $ref: '#/components/schemas/SecondArcBody'
      - $ref: '#/components/schemas/ThirdArcBody'
      description: An arc, shaped by the order.
    AxisBody:
      type: object
      description: One axis of the answer.
      required:
      - t_min
      - blocked
      - switch_times
      - arcs
      properties:
        arcs:
          type: array
          items:
            $ref: '#/components/schemas/AxisArcBody'
          description: |-
            Its arcs, contiguous from 0 to its arrival: `{u, …, x, v}` in second order,
            `{j, …, x, v, a}` in third. Their states are exact; `t_start` and `t_end` are
            absolute times, so an arc much shorter than the move has its duration only to a
            rounding unit of them: integrate an arc from its own start state.
        blocked:
          type: array
          items:
            type: array
            items:
              type: number
              format: double
          description: |-
            The spans of time (s) longer than t_min in which this axis cannot arrive, each
            `[from, to]`: a synchronized move ends at neither inside one. Empty for most axes.
        switch_times:
          type: array
          items:
            type: number
            format: double
          description: The instants its control changes (s), ascending.
        t_min:
          type: number
          format: double
          description: The axis's own least time, alone (s).
    BangBangBody:
      type: object
      description: The plain bang-bang move, which ignores the load.
      required:
      - t_final
      - residual_sway
      properties:
        residual_sway:
          type: number
          format: double
          description: 'The amplitude of the sway q left after it (m): 4·(a_max/ω²)·sin²(ω·t_final/4).'
        t_final:
          type: number
          format: double
          description: 2·√(|x_target|/a_max) (s).
    BatchAnswer:
      type: object
      description: The answer to a batch in JSON.
      required:
      - results
      - errors
      properties:
        errors:
          type: integer
          description: How many items have a problem.
          minimum: 0
        results:
          type: array
          items:
            $ref: '#/components/schemas/BatchResult'
          description: One result per item, in the items' order.
    BatchItem:
      description: One POST /solve body a line (see SolveRequest); a line that is not one is answered with its problem
    BatchRequest:
      type: object
      required:
      - items
      properties:
        items:
          type: array
          items:
            description: One POST /solve body (see SolveRequest); an item that is not one is answered with its problem
          description: The questions, each what a POST /solve takes
          maxItems: 10000
      additionalProperties: false
    BatchResult:
      oneOf:
      - type: object
        required:
        - index
        - ok
        - solution
        properties:
          index:
            type: integer
            description: The item's position in the request, from 0.
            minimum: 0
          ok:
            type: boolean
            description: 'True: the item was solved.'
          solution:
            $ref: '#/components/schemas/Solution'
            description: Exactly what `/solve` answers for this item.
      - type: object
        required:
        - index
        - ok
        - error
        properties:
          error:
            $ref: '#/components/schemas/Problem'
            description: The problem `/solve` would answer for this item, naming the parameter.
          index:
            type: integer
            description: The item's position in the request, from 0.
            minimum: 0
          ok:
            type: boolean
            description: 'False: the item has a problem.'
      description: 'One item''s result: the `/solve` answer, or the problem with that item.'
    CaseBody:
      type: string
      description: |-
        Where the start lies relative to the switching curve through the target (after
        braking into the limits): `origin` (already at the target), `on_curve`,
        `above_curve` (brake first) or `below_curve` (push first).
      enum:
      - origin
      - on_curve
      - above_curve
      - below_curve
    Certificate:
      type: object
      description: |-
        The costate that certifies a time-optimal answer by the maximum principle, with the
        cost multiplier λ0 = 1: H = 1 + λ·(A·x + B·u) is 0 along the path, u is at its upper
        bound where σ = Bᵀ·λ < 0 and at its lower bound where σ > 0, and σ is 0 at every
        switch and nowhere else inside an arc. λ(t) = e^(−Aᵀ·t)·λ(0).
      required:
      - state
      - costate
      - switching_function
      properties:
        costate:
          type: array
          items:
            type: number
            format: double
          description: λ(0), one entry per state entry.
        state:
          type: array
          items:
            type: string
          description: The state's entries, in order; the costate's entries follow them.
          example:
          - x
          - v
        switching_function:
          type: string
          description: Which combination of the costate σ is, in the state's names.
          example: lambda_v
    CertificateFields:
      type: object
      description: What `certificate=true` adds to a solution (nothing without it).
      properties:
        certificate:
          oneOf:
          - $ref: '#/components/schemas/Certificate'
            description: |-
              With certificate=true: the costate that certifies the answer, or null when
              there is none of this form (certificate_reason says why).
          - type: 'null'
        certificate_reason:
          type: string
          description: |-
            With certificate=true and a null certificate: why there is none (the start is
            the target, a velocity or acceleration limit is active, or the costate is beyond
            floating point at the problem's scale).
    CheckedBody:
      type: object
      description: The checked answers.
      required:
      - model
      - seed
      - params
      - score
      - max
      - scaled
      - parts
      - receipt
      properties:
        lms:
          oneOf:
          - $ref: '#/components/schemas/Posted'
            description: |-
              For a check in an LTI session with a gradebook column: whether the score reached
              the platform. Absent otherwise.
          - type: 'null'
        max:
          type: integer
          description: Parts asked.
          minimum: 0
        model:
          type: string
        params:
          type: object
          description: The problem's parameters, to play its solution.
        parts:
          type: array
          items:
            $ref: '#/components/schemas/PartResult'
        receipt:
          type: string
          description: |-
            A compact JWS (HS256) over the code, the seed, the score and the time, signed
            with the server's secret; `POST /exercise/verify` tells whether it is genuine.
        scaled:
          type: number
          format: double
          description: score / max, to three decimals.
        score:
          type: integer
          description: Parts right.
          minimum: 0
        seed:
          type: integer
          format: int64
          maximum: 4294967295
          minimum: 0
    CompareRequest:
      type: object
      required:
      - x0
      - v0
      - u_max
      - duration
      properties:
        duration:
          type: number
          format: double
          description: 'The duration T (s): every schedule ends at the target at rest at T. At least the minimum time t_min; a shorter one is refused (422 naming duration, with t_min in the detail).'
          examples:
          - 6.0
          maximum: 1000000000000
          minimum: 1.0e-12
        samples:
          type: integer
          description: Number of evenly spaced samples of each schedule over [0, duration]; every arc boundary (each switch instant) is added when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        u_max:
          type: number
          format: double
          description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        u_min:
          type: number
          format: double
          description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
          maximum: -1.0e-12
          minimum: -1000000000000
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_max). Absent: no velocity limit, the only case /compare answers.'
          maximum: 1000000000000
          minimum: 1.0e-12
        v_min:
          type: number
          format: double
          description: 'Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_min). Absent: no velocity limit, the only case /compare answers.'
          maximum: -1.0e-12
          minimum: -1000000000000
        v_target:
          type: number
          format: double
          description: 'Target velocity (m/s): the criteria are compared for a target at rest, so any value but 0 is refused (422 naming v_target).'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: Target position (m).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    Comparison:
      type: object
      description: The inputs echoed, the minimum time, and the four schedules.
      required:
      - x0
      - v0
      - u_max
      - u_min
      - x_target
      - v_target
      - duration
      - samples
      - t_min
      - schedules
      properties:
        duration:
          type: number
          format: double
        samples:
          type: integer
          minimum: 0
        schedules:
          $ref: '#/components/schemas/Schedules'
        t_min:
          type: number
          format: double
          description: 'The minimum time (s): no schedule reaches the target sooner.'
        u_max:
          type: number
          format: double
        u_min:
          type: number
          format: double
        v0:
          type: number
          format: double
        v_target:
          type: number
          format: double
        x0:
          type: number
          format: double
        x_target:
          type: number
          format: double
    ControllerName:
      type: string
      description: The controller driving the plant; default `switching_curve`.
      enum:
      - open_loop
      - switching_curve
      - boundary_layer
      - hybrid
      - fhan
    CostateColumns:
      type: object
      description: 'With certificate=true and a certificate: the costate and the switching function at each sample, lambda_<entry> for each entry of the certificate''s state, and sigma_curve.'
      properties:
        lambda_a:
          type: array
          items:
            type: number
            format: double
          description: λa at each sample (jerk).
        lambda_p:
          type: array
          items:
            type: number
            format: double
          description: λp at each sample (crane).
        lambda_q:
          type: array
          items:
            type: number
            format: double
          description: λq at each sample (crane).
        lambda_v:
          type: array
          items:
            type: number
            format: double
          description: λv at each sample (double integrator, jerk, oscillator, crane).
        lambda_w:
          type: array
          items:
            type: number
            format: double
          description: λw at each sample (crane).
        lambda_x:
          type: array
          items:
            type: number
            format: double
          description: λx at each sample (double integrator, jerk, oscillator).
        sigma:
          type: array
          items:
            type: number
            format: double
          description: The switching function σ = Bᵀ·λ at each sample; 0 at each switch instant.
        sigma_curve:
          type: object
          description: 'σ over [0, t_final] as cubic Bézier pieces for drawing it: start (x0, y0), controls (c1x, c1y) and (c2x, c2y), end (x1, y1), x the time (s). Each piece is the cubic through both ends with both slopes: σ itself where it is a polynomial, within 6.2e-5 of its amplitude where it has a sinusoid. Every switch instant ends a piece.'
          required:
          - x0
          - y0
          - c1x
          - c1y
          - c2x
          - c2y
          - x1
          - y1
          properties:
            c1x:
              type: array
              items:
                type: number
                format: double
            c1y:
              type: array
              items:
                type: number
                format: double
            c2x:
              type: array
              items:
                type: number
                format: double
            c2y:
              type: array
              items:
                type: number
                format: double
            x0:
              type: array
              items:
                type: number
                format: double
            x1:
              type: array
              items:
                type: number
                format: double
            y0:
              type: array
              items:
                type: number
                format: double
            y1:
              type: array
              items:
                type: number
                format: double
    CraneArcBody:
      type: object
      description: |-
        One piece under constant trolley acceleration u: with τ = t − t_start,
        p = p_start + v_start·τ + u·τ²/2, and the load's offset q (w = q′) turns about
        −u/ω²: q = −u/ω² + (q_start + u/ω²)·cos ωτ + (w_start/ω)·sin ωτ.
      required:
      - u
      - t_start
      - t_end
      - p_start
      - v_start
      - q_start
      - w_start
      - p_end
      - v_end
      - q_end
      - w_end
      properties:
        p_end:
          type: number
          format: double
        p_start:
          type: number
          format: double
        q_end:
          type: number
          format: double
        q_start:
          type: number
          format: double
        t_end:
          type: number
          format: double
        t_start:
          type: number
          format: double
        u:
          type: number
          format: double
          description: 'The trolley''s acceleration on this arc: ±a_max.'
        v_end:
          type: number
          format: double
        v_start:
          type: number
          format: double
        w_end:
          type: number
          format: double
        w_start:
          type: number
          format: double
    CraneBangBangSamples:
      type: object
      description: |-
        The plain bang-bang move and the free swing it leaves, sampled over
        [0, max(t_final, bang_bang.t_final) + 3π/ω] (a sway period and a half past the later
        move): `samples` evenly spaced instants plus its switch and its end, exactly. From its
        end the trolley rests at x_target and the load swings freely, ±bang_bang.residual_sway.
      required:
      - t
      - p
      - v
      - q
      - w
      - u
      properties:
        p:
          type: array
          items:
            type: number
            format: double
          description: The trolley's position (m).
        q:
          type: array
          items:
            type: number
            format: double
          description: The load's offset from below the trolley (m).
        t:
          type: array
          items:
            type: number
            format: double
          description: Times (s), from 0, ascending.
        theta:
          type: array
          items:
            type: number
            format: double
          description: θ = q/L (rad), only when length is given.
        u:
          type: array
          items:
            type: number
            format: double
          description: 'The trolley''s acceleration from each time on (m/s²): ±a_max, then 0.'
        v:
          type: array
          items:
            type: number
            format: double
          description: The trolley's velocity (m/s).
        w:
          type: array
          items:
            type: number
            format: double
          description: Its rate q′ (m/s).
    CraneSolution:
      allOf:
      - $ref: '#/components/schemas/CertificateFields'
      - type: object
        required:
        - x_target
        - a_max
        - omega
        - length
        - t_final
        - switches
        - switch_times
        - arcs
        - bang_bang
        - zv_shaped
        - summary
        properties:
          a_max:
            type: number
            format: double
          arcs:
            type: array
            items:
              $ref: '#/components/schemas/CraneArcBody'
            description: Arcs of the trolley's acceleration ±a_max, contiguous from 0 to t_final.
          bang_bang:
            $ref: '#/components/schemas/BangBangBody'
          length:
            type:
            - number
            - 'null'
            format: double
            description: The rope length (m); null when omega was given.
          omega:
            type: number
            format: double
            description: The pendulum's frequency (rad/s), given or √(g/length).
          summary:
            type: string
            description: Where t_final lies between the plain and the shaped move, with the numbers.
          switch_times:
            type: array
            items:
              type: number
              format: double
            description: Every switch instant (s), ascending, symmetric about t_final/2.
          switches:
            type: integer
            description: 3, or 1 where the plain bang-bang move leaves no sway.
            maximum: 3
            minimum: 1
          t_final:
            type: number
            format: double
            description: Least time to rest at x_target with no sway (s).
          x_target:
            type: number
            format: double
          zv_shaped:
            $ref: '#/components/schemas/ZvShapedBody'
      description: |-
        The time-optimal swing-free move: the inputs echoed, the arcs, what is read off
        them, and the two moves it lies between.
    CraneSolveRequest:
      type: object
      required:
      - x_target
      - a_max
      properties:
        a_max:
          type: number
          format: double
          description: The trolley's acceleration bound a_max (m/s²), > 0.
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        length:
          type: number
          format: double
          description: 'The rope length L (m), > 0: the pendulum''s frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L. Absent: omega is given instead; exactly one of length and omega is required.'
          examples:
          - 5.0
          maximum: 1000000000000
          minimum: 1.0e-12
        omega:
          type: number
          format: double
          description: 'The pendulum''s frequency ω (rad/s), > 0. Give length or omega, not both. Absent: length is given instead; exactly one of length and omega is required.'
          maximum: 1000000000000
          minimum: 1.0e-12
        x_target:
          type: number
          format: double
          description: 'The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.'
          examples:
          - 10.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    CraneTrajectory:
      allOf:
      - $ref: '#/components/schemas/CostateColumns'
      - type: object
        required:
        - solution
        - t
        - p
        - v
        - q
        - w
        - u
        - bang_bang
        properties:
          bang_bang:
            $ref: '#/components/schemas/CraneBangBangSamples'
          p:
            type: array
            items:
              type: number
              format: double
            description: The trolley's position (m).
          q:
            type: array
            items:
              type: number
              format: double
            description: The load's horizontal offset from below the trolley, q = L·θ (m).
          solution:
            $ref: '#/components/schemas/CraneSolution'
          t:
            type: array
            items:
              type: number
              format: double
            description: Times (s), from 0 to t_final, ascending, every switch instant included.
          theta:
            type: array
            items:
              type: number
              format: double
            description: The rope's angle θ = q/L (rad), only when length is given.
          u:
            type: array
            items:
              type: number
              format: double
            description: The trolley's acceleration applied from each time on (m/s²); 0 at t_final.
          v:
            type: array
            items:
              type: number
              format: double
            description: The trolley's velocity (m/s).
          w:
            type: array
            items:
              type: number
              format: double
            description: Its rate q′ (m/s).
      description: 'A sampled crane move: columnar arrays of equal length and the solution.'
    CraneTrajectoryRequest:
      type: object
      required:
      - x_target
      - a_max
      properties:
        a_max:
          type: number
          format: double
          description: The trolley's acceleration bound a_max (m/s²), > 0.
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        format:
          type: string
          description: json, or csv (header t,p,v,q,w,u, and theta when length is given; one row per sample).
          default: json
          enum:
          - json
          - csv
        length:
          type: number
          format: double
          description: 'The rope length L (m), > 0: the pendulum''s frequency is ω = √(g/L), g = 9.80665 m/s². Give length or omega, not both. With length the trajectory adds theta = q/L. Absent: omega is given instead; exactly one of length and omega is required.'
          examples:
          - 5.0
          maximum: 1000000000000
          minimum: 1.0e-12
        omega:
          type: number
          format: double
          description: 'The pendulum''s frequency ω (rad/s), > 0. Give length or omega, not both. Absent: length is given instead; exactly one of length and omega is required.'
          maximum: 1000000000000
          minimum: 1.0e-12
        samples:
          type: integer
          description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        x_target:
          type: number
          format: double
          description: 'The distance to move the trolley (m), not 0: from rest at 0 to rest at x_target, with no sway left.'
          examples:
          - 10.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    CreatedBody:
      type: object
      description: A new exercise's code and the three ways to give it to students.
      required:
      - code
      - url
      - embed
      - scorm
      properties:
        code:
          type: string
          description: 'The definition, encoded: the exercise itself (no state is kept).'
        embed:
          type: string
          description: An `<iframe>` of the play page, 800×600.
        scorm:
          type: string
          description: 'The SCORM 1.2 package: `/exercise/scorm.zip?e=CODE`.'
        url:
          type: string
          description: 'The play page: `/exercise/play?e=CODE`; each visitor draws a seed of their own.'
    CurveBody:
      type: object
      description: |-
        Points of the switching curve through the target, by v ascending (with velocity
        limits, the coast lines' far ends first and last).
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
    ExerciseAnswers:
      type: object
      description: Answers to check, as `POST /exercise/check` takes them.
      required:
      - answers
      properties:
        answers:
          type: object
          description: |-
            Each asked part's answer: a number, a whole number, `"+"`/`"-"`, or `{"x", "v"}`;
            a part left out, or null, counts as wrong.
        e:
          type:
          - string
          - 'null'
          description: The exercise's code (or `session`).
          example: 1.WyJkb3VibGUiLFswLDEsMl0seyJ2MCI6Wy01LjAsNS4wXSwieDAiOlstMTAuMCwxMC4wXX0seyJ1X21heCI6Mi4wfSwwLjUsMC4wMSwiU3RvcCB0aGUgY2FydCJd
          maxLength: 2048
        learner:
          type:
          - string
          - 'null'
          description: A learner's id, hashed to the seed (or `seed`; exactly one).
          maxLength: 200
        seed:
          type:
          - integer
          - 'null'
          format: int64
          description: The problem's seed (or `learner`; exactly one).
          example: 7
          maximum: 4294967295
          minimum: 0
        session:
          type:
          - string
          - 'null'
          description: An LTI session token, in place of e, seed and learner.
          maxLength: 2048
      additionalProperties: false
    ExerciseDefinition:
      type: object
      description: An exercise definition, as `POST /exercise` takes it.
      required:
      - model
      - ask
      - step
      properties:
        ask:
          type: array
          items:
            type: string
          description: The parts asked, from the model's list (`GET /exercise/models`), each once.
          example:
          - first_control
          - t_switch
          - t_final
          minItems: 1
        fixed:
          type:
          - object
          - 'null'
          description: 'Fixed parameters: `{"u_max": 2}`. Every required parameter is drawn or fixed.'
        model:
          type: string
          description: The model, one of those `GET /exercise/models` lists.
          example: double
        ranges:
          type:
          - object
          - 'null'
          description: |-
            Drawn parameters: `{"x0": [-10, 10]}`, each within the parameter's allowed range
            and holding a multiple of `step`.
        step:
          type: number
          format: double
          description: The grid the drawn values lie on (> 0, at most 1e6).
          example: 0.5
          maximum: 1000000
          exclusiveMinimum: 0
        title:
          type:
          - string
          - 'null'
          description: Up to 120 characters.
          maxLength: 120
        tolerance:
          type:
          - number
          - 'null'
          format: double
          description: 'The relative tolerance of a number: in (0, 0.5]; 0.01 when absent.'
          maximum: 0.5
          exclusiveMinimum: 0
      additionalProperties: false
    ExerciseModelBody:
      type: object
      description: A model that takes exercises, and its parts.
      required:
      - model
      - name
      - operation
      - page
      - parts
      properties:
        model:
          type: string
          description: Its name in a definition.
        name:
          type: string
        operation:
          type: string
          description: |-
            Its solve operation in the parameter table (`/js/spec.js`), whose numbers a
            definition ranges or fixes.
        page:
          type: string
          description: Its page.
        parts:
          type: array
          items:
            $ref: '#/components/schemas/Part'
    ExerciseReceipt:
      type: object
      description: A receipt to verify.
      required:
      - receipt
      properties:
        receipt:
          type: string
          description: A receipt from `POST /exercise/check`.
          example: eyJhbGciOiJIUzI1NiIsInR5cCI6IkpXVCJ9.e30.c2lnbmF0dXJl
          maxLength: 2048
      additionalProperties: false
    Field:
      type: object
      description: |-
        The time-to-go over the grid: the problem echoed, the grid, the values, the
        isochrones, and the marked start.
      required:
      - u_max
      - u_min
      - x_target
      - v_target
      - v_max
      - v_min
      - x
      - v
      - t_final
      - t_min
      - t_max
      - isochrones
      properties:
        isochrones:
          type: array
          items:
            $ref: '#/components/schemas/IsochroneBody'
          description: One curve per level, by level as asked (the default levels ascending).
        start:
          $ref: '#/components/schemas/StartBody'
          description: Only with x0 and v0.
        t_final:
          type: array
          items:
            type: array
            items:
              type: number
              format: double
          description: 'nv rows of nx values: t_final[i][j] is the minimum time (s) from (x[j], v[i]).'
        t_max:
          type: number
          format: double
          description: The largest value of t_final (s).
        t_min:
          type: number
          format: double
          description: The least value of t_final (s).
        u_max:
          type: number
          format: double
        u_min:
          type: number
          format: double
        v:
          type: array
          items:
            type: number
            format: double
          description: The grid's velocities (m/s), nv of them, ascending from v_from to v_to.
        v_max:
          type:
          - number
          - 'null'
          format: double
          description: Null when there is no velocity limit.
        v_min:
          type:
          - number
          - 'null'
          format: double
          description: Null when there is no velocity limit.
        v_target:
          type: number
          format: double
        x:
          type: array
          items:
            type: number
            format: double
          description: The grid's positions (m), nx of them, ascending from x_from to x_to.
        x_target:
          type: number
          format: double
    FieldRequest:
      type: object
      required:
      - u_max
      properties:
        isochrones:
          type: array
          items:
            type: number
            format: double
            maximum: 1000000000000
            minimum: 1.0e-12
          description: 'The levels of time-to-go to draw (s): comma-separated in a query (isochrones=1,2.5,4; empty for none), an array in JSON. Absent: up to 8 round levels up to the largest time-to-go at the grid''s corners, and the start''s level when x0 and v0 are given.'
          maxItems: 32
        nv:
          type: integer
          description: Grid points along v, both ends included; nx·nv is at most 250000.
          default: 101
          maximum: 1001
          minimum: 2
        nx:
          type: integer
          description: Grid points along x, both ends included; nx·nv is at most 250000.
          default: 101
          maximum: 1001
          minimum: 2
        u_max:
          type: number
          format: double
          description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        u_min:
          type: number
          format: double
          description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
          maximum: -1.0e-12
          minimum: -1000000000000
        v0:
          type: number
          format: double
          description: 'The start''s velocity (m/s), with x0. Absent: no start; x0 and v0 go together.'
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_from:
          type: number
          format: double
          description: The grid's first velocity (m/s); the default is the page's range of v0.
          default: -5.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
          maximum: 1000000000000
          minimum: 1.0e-12
        v_min:
          type: number
          format: double
          description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
          maximum: -1.0e-12
          minimum: -1000000000000
        v_target:
          type: number
          format: double
          description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_to:
          type: number
          format: double
          description: The grid's last velocity (m/s), greater than v_from.
          default: 5.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: 'A start to mark (m): with v0, the answer adds its time-to-go (start) and the default levels add its level. Absent: no start; x0 and v0 go together.'
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_from:
          type: number
          format: double
          description: The grid's first position (m); the default is the page's range of x0.
          default: -10.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: Target position (m).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_to:
          type: number
          format: double
          description: The grid's last position (m), greater than x_from.
          default: 10.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    IsochroneBody:
      type: object
      description: 'One isochrone: a closed curve ordered along it, its first point repeated at the end.'
      required:
      - t
      - x
      - v
      properties:
        t:
          type: number
          format: double
          description: The level (s).
        v:
          type: array
          items:
            type: number
            format: double
          description: Velocities of the curve's points (m/s).
        x:
          type: array
          items:
            type: number
            format: double
          description: Positions of the curve's points (m).
    JerkArcBody:
      type: object
      description: |-
        One constant-jerk piece: with τ = t − t_start,
        a = a_start + j·τ, v = v_start + a_start·τ + j·τ²/2,
        x = x_start + v_start·τ + a_start·τ²/2 + j·τ³/6.
      required:
      - j
      - t_start
      - t_end
      - x_start
      - v_start
      - a_start
      - x_end
      - v_end
      - a_end
      properties:
        a_end:
          type: number
          format: double
        a_start:
          type: number
          format: double
        j:
          type: number
          format: double
          description: 'The jerk on this arc (m/s³): ±j_max, or 0 while |a| = a_max or |v| = v_max.'
        t_end:
          type: number
          format: double
        t_start:
          type: number
          format: double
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
    JerkSolution:
      allOf:
      - $ref: '#/components/schemas/CertificateFields'
      - type: object
        required:
        - x0
        - v0
        - a0
        - j_max
        - x_target
        - a_max
        - v_max
        - profile
        - t_final
        - switches
        - switch_times
        - arcs
        properties:
          a0:
            type: number
            format: double
          a_max:
            type:
            - number
            - 'null'
            format: double
            description: Null when there is no acceleration limit.
          arcs:
            type: array
            items:
              $ref: '#/components/schemas/JerkArcBody'
            description: Constant-jerk pieces (at most 7), contiguous from 0 to t_final; empty at the target.
          j_max:
            type: number
            format: double
          profile:
            type: string
            description: |-
              One sign per arc for its jerk: `+`, `-` or `0` (`+-+` for jerk only,
              `+0-0-0+` for an S-curve reaching both limits), or `rest` when there are no arcs.
          switch_times:
            type: array
            items:
              type: number
              format: double
            description: Every instant the jerk changes (s), ascending.
          switches:
            type: integer
            description: |-
              Number of jerk changes: at most 2 without limits, at most 6 with them from inside
              them, and at most 8 for a start braked back inside them first (two arcs of braking,
              then at most seven).
            maximum: 8
            minimum: 0
          t_final:
            type: number
            format: double
            description: Minimum time to reach rest at the target (s).
          v0:
            type: number
            format: double
          v_max:
            type:
            - number
            - 'null'
            format: double
            description: Null when there is no velocity limit.
          x0:
            type: number
            format: double
          x_target:
            type: number
            format: double
      description: |-
        The time-optimal jerk-limited solution: the inputs echoed, the arcs, and what is
        read off them.
    JerkSolveRequest:
      type: object
      required:
      - x0
      - v0
      - j_max
      properties:
        a0:
          type: number
          format: double
          description: Initial acceleration a0 (m/s²).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        a_max:
          type: number
          format: double
          description: 'Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no acceleration limit.'
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: 1.0e-12
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        j_max:
          type: number
          format: double
          description: 'Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no velocity limit.'
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: 1.0e-12
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: 'Target position (m): the move ends there at rest (v = a = 0).'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    JerkTrajectory:
      allOf:
      - $ref: '#/components/schemas/CostateColumns'
      - type: object
        required:
        - solution
        - t
        - x
        - v
        - a
        - j
        properties:
          a:
            type: array
            items:
              type: number
              format: double
            description: Acceleration at each time (m/s²).
          j:
            type: array
            items:
              type: number
              format: double
            description: Jerk applied from each time on (m/s³); 0 at t_final.
          solution:
            $ref: '#/components/schemas/JerkSolution'
          t:
            type: array
            items:
              type: number
              format: double
            description: Times (s), from 0 to t_final, ascending, every switch instant included.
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
      description: 'A sampled jerk-limited trajectory: columnar arrays of equal length and the solution.'
    JerkTrajectoryRequest:
      type: object
      required:
      - x0
      - v0
      - j_max
      properties:
        a0:
          type: number
          format: double
          description: Initial acceleration a0 (m/s²).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        a_max:
          type: number
          format: double
          description: 'Acceleration limit a_max (m/s²), > 0: |a| ≤ a_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no acceleration limit.'
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: 1.0e-12
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        format:
          type: string
          description: json, or csv (header t,x,v,a,j, one row per sample).
          default: json
          enum:
          - json
          - csv
        j_max:
          type: number
          format: double
          description: 'Jerk bound j_max (m/s³), > 0: the jerk (rate of change of acceleration) is within ±j_max.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        samples:
          type: integer
          description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Velocity limit v_max (m/s), > 0: |v| ≤ v_max. A start beyond it (or carried past it by its acceleration) is braked back first, as Ruckig does. Absent: no velocity limit.'
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: 1.0e-12
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: 'Target position (m): the move ends there at rest (v = a = 0).'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    LinearArc:
      type: object
      description: |-
        A piece of a schedule on which u is linear in t: with τ = t − t_start and
        k = (u_end − u_start)/(t_end − t_start), u = u_start + k·τ,
        v = v_start + u_start·τ + k·τ²/2, x = x_start + v_start·τ + u_start·τ²/2 + k·τ³/6.
      required:
      - u_start
      - u_end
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
        u_end:
          type: number
          format: double
          description: 'The control at t_end (m/s²): equal to u_start on a bang, a coast or a rest.'
        u_start:
          type: number
          format: double
          description: The control at t_start (m/s²).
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
    MinJerkSchedule:
      type: object
      description: |-
        The minimum-jerk schedule. Its u is cubic in t, so it is one quintic, not arcs of
        linear u: with τ = t/duration and w = v0·duration,
        x = x0 + w·τ + a3·τ³ + a4·τ⁴ + a5·τ⁵. Where the quintic leaves the bounds there
        are no columns and no costs: only `method` (the reason) and `least_duration`.
      required:
      - method
      properties:
        energy:
          type:
          - number
          - 'null'
          format: double
          description: ∫u² dt over [0, duration] (m²/s³).
        fuel:
          type:
          - number
          - 'null'
          format: double
          description: ∫|u| dt over [0, duration] (m/s).
        jerk_cost:
          type:
          - number
          - 'null'
          format: double
          description: ∫u'² dt over [0, duration] (m²/s⁵), the least of any move with u = 0 at both ends.
        least_duration:
          type:
          - number
          - 'null'
          format: double
          description: |-
            Where it does not fit: the least duration (s) at which its peak |u| is within
            the bounds, to rounding. With v0 ≠ 0 the durations at which it fits can have a gap,
            so this can be below the requested duration (found from every duration at which an
            extreme of u touches a bound, not by a scan).
        method:
          type: string
          description: How the schedule was computed, or why there is none.
        peak_u:
          type:
          - number
          - 'null'
          format: double
          description: The largest |u| (m/s²).
        quintic:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: '[a3, a4, a5], the quintic''s coefficients of τ³, τ⁴, τ⁵ (m).'
        t:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Times (s), from 0 to duration, ascending (absent where it does not fit).
        t_final:
          type:
          - number
          - 'null'
          format: double
          description: 'When the target is reached (s): the duration.'
        u:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Control at each time (m/s²), cubic in t; 0 at both ends.
        v:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Velocity at each time (m/s); the last is 0.
        x:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: Position at each time (m), samples of the quintic; the last is the target.
    Oembed:
      type: object
      description: An oEmbed 1.0 `rich` response.
      required:
      - type
      - version
      - title
      - provider_name
      - provider_url
      - html
      - width
      - height
      properties:
        height:
          type: integer
          format: int64
          description: 'The iframe''s height (px): 600, or less to fit maxheight.'
          minimum: 0
        html:
          type: string
          description: An `<iframe>` of `/embed` with the page's query parameters.
        provider_name:
          type: string
        provider_url:
          type: string
        thumbnail_height:
          type:
          - integer
          - 'null'
          format: int64
          minimum: 0
        thumbnail_url:
          type:
          - string
          - 'null'
          description: |-
            The page's phase plane as a PNG (`/figure/phase.png` with its parameters),
            1200×630 or less to fit maxwidth and maxheight; absent when the page's problem
            has no answer.
        thumbnail_width:
          type:
          - integer
          - 'null'
          format: int64
          minimum: 0
        title:
          type: string
        type:
          type: string
          description: 'Always `rich`: the embed is HTML.'
        version:
          type: string
          description: Always `1.0`.
        width:
          type: integer
          format: int64
          description: 'The iframe''s width (px): 800, or less to fit maxwidth.'
          minimum: 0
    OscillatorArcBody:
      type: object
      description: |-
        One constant-control piece: with c = u/ω² and τ = t − t_start,
        x = c + (x_start − c)·cos ωτ + (v_start/ω)·sin ωτ (a clockwise circle about (c, 0)
        in the (x, v/ω) plane).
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
          description: 'The control on this arc: ±u_max.'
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
    OscillatorSolution:
      allOf:
      - $ref: '#/components/schemas/CertificateFields'
      - type: object
        required:
        - x0
        - v0
        - omega
        - u_max
        - t_final
        - switches
        - switch_times
        - arcs
        properties:
          arcs:
            type: array
            items:
              $ref: '#/components/schemas/OscillatorArcBody'
            description: Arcs of u = ±u_max, contiguous from 0 to t_final; empty at the origin.
          omega:
            type: number
            format: double
          switch_times:
            type: array
            items:
              type: number
              format: double
            description: Every switch instant (s), ascending; consecutive ones are π/ω apart.
          switches:
            type: integer
            description: |-
              Number of switches: it grows with the distance from the origin (about one per
              2·u_max/ω²).
            maximum: 100000
            minimum: 0
          switching_curve:
            type:
            - array
            - 'null'
            items:
              $ref: '#/components/schemas/SwitchingArcBody'
            description: |-
              With curve=true: the switching curve's semicircles, nearest the origin first,
              alternating sides, out past the start.
          t_final:
            type: number
            format: double
            description: Minimum time to reach rest at the origin (s).
          u_max:
            type: number
            format: double
          v0:
            type: number
            format: double
          x0:
            type: number
            format: double
      description: 'The time-optimal solution: the inputs echoed, the arcs, and what is read off them.'
    OscillatorSolveRequest:
      type: object
      required:
      - x0
      - v0
      - omega
      - u_max
      properties:
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        curve:
          type: boolean
          description: 'Add the switching curve: its semicircles in the (x, v/ω) plane, far enough to cover the start.'
          default: false
        omega:
          type: number
          format: double
          description: 'Natural frequency ω (rad/s), > 0: the system is x'''' + ω²·x = u.'
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        u_max:
          type: number
          format: double
          description: 'Control bound u_max (m/s²), > 0: |u| ≤ u_max.'
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).
          examples:
          - 5.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    OscillatorTrajectory:
      allOf:
      - $ref: '#/components/schemas/CostateColumns'
      - type: object
        required:
        - solution
        - t
        - x
        - v
        - u
        properties:
          solution:
            $ref: '#/components/schemas/OscillatorSolution'
          t:
            type: array
            items:
              type: number
              format: double
            description: Times (s), from 0 to t_final, ascending, every switch instant included.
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
      description: 'A sampled trajectory: columnar arrays of equal length and the solution.'
    OscillatorTrajectoryRequest:
      type: object
      required:
      - x0
      - v0
      - omega
      - u_max
      properties:
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        format:
          type: string
          description: json, or csv (header t,x,v,u, one row per sample).
          default: json
          enum:
          - json
          - csv
        omega:
          type: number
          format: double
          description: 'Natural frequency ω (rad/s), > 0: the system is x'''' + ω²·x = u.'
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        samples:
          type: integer
          description: Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        u_max:
          type: number
          format: double
          description: 'Control bound u_max (m/s²), > 0: |u| ≤ u_max.'
          examples:
          - 1.0
          maximum: 1000000000000
          minimum: 1.0e-12
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m). A start needing more than 100000 switches is refused (422 naming x0, with the count).
          examples:
          - 5.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    Part:
      type: object
      description: One part a model can ask.
      required:
      - ask
      - kind
      - label
      - unit
      properties:
        ask:
          type: string
          description: Its name in `ask`, in the answers and in the page's input names.
        kind:
          $ref: '#/components/schemas/PartKind'
        label:
          type: string
          description: What it asks, in words.
        unit:
          type:
          - string
          - 'null'
          description: The unit of its value, if it has one.
    PartKind:
      type: string
      description: The shape of a part's answer.
      enum:
      - number
      - count
      - sign
      - point
    PartResult:
      type: object
      description: The outcome of one part.
      required:
      - ask
      - correct
      - expected
      - given
      - feedback
      properties:
        ask:
          type: string
        correct:
          type: boolean
        expected:
          description: The exact answer, in the part's shape (a number, a count, "+"/"-", or {x, v}).
        feedback:
          type: string
          description: Why the exact answer is what it is, and what a wrong one missed.
        given:
          description: The answer given, in the same shape; null when the part was left out.
    Posted:
      type: object
      description: Whether a score reached the platform's gradebook.
      required:
      - posted
      properties:
        posted:
          type: boolean
        status:
          type:
          - string
          - 'null'
          description: Why not, when it did not (the platform's status, or the call's failure).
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
    ProblemBodyOut:
      type: object
      description: A student's problem.
      required:
      - model
      - title
      - params
      - ask
      - parts
      - tolerance
      - seed
      properties:
        ask:
          type: array
          items:
            type: string
          description: The parts asked, in order.
        model:
          type: string
        params:
          type: object
          description: Every drawn and fixed parameter of the model's solve.
        parts:
          type: array
          items:
            $ref: '#/components/schemas/Part'
        seed:
          type: integer
          format: int64
          maximum: 4294967295
          minimum: 0
        title:
          type: string
        tolerance:
          type: number
          format: double
    Schedule:
      type: object
      description: 'One schedule over [0, duration]: columns of equal length, its arcs and its costs.'
      required:
      - t
      - x
      - v
      - u
      - t_final
      - fuel
      - energy
      - peak_u
      - arcs
      - method
      properties:
        arcs:
          type: array
          items:
            $ref: '#/components/schemas/LinearArc'
          description: Contiguous arcs from 0 to duration, u linear in t on each.
        energy:
          type: number
          format: double
          description: ∫u² dt over [0, duration] (m²/s³).
        fuel:
          type: number
          format: double
          description: ∫|u| dt over [0, duration] (m/s).
        method:
          type: string
          description: How the schedule was computed, in a few words.
        peak_u:
          type: number
          format: double
          description: The largest |u| (m/s²).
        t:
          type: array
          items:
            type: number
            format: double
          description: Times (s), from 0 to duration, ascending, every arc boundary included.
        t_final:
          type: number
          format: double
          description: When the target is reached (s); a schedule that arrives early rests there.
        u:
          type: array
          items:
            type: number
            format: double
          description: |-
            Control at each time (m/s²): at an arc boundary the next arc's, at duration the
            last arc's final value.
        v:
          type: array
          items:
            type: number
            format: double
          description: Velocity at each time (m/s); the last is 0.
        x:
          type: array
          items:
            type: number
            format: double
          description: Position at each time (m); the last is the target.
    Schedules:
      type: object
      description: The four schedules, each the least of the four on its own criterion.
      required:
      - time_optimal
      - min_fuel
      - min_energy
      - min_jerk
      properties:
        min_energy:
          $ref: '#/components/schemas/Schedule'
          description: u linear in t where no bound is active, saturated where one is; the least ∫u² dt.
        min_fuel:
          $ref: '#/components/schemas/Schedule'
          description: 'Bang-off-bang: full push, coast, full brake; the least ∫|u| dt.'
        min_jerk:
          $ref: '#/components/schemas/MinJerkSchedule'
          description: The quintic of least ∫u'² dt, where it fits the bounds.
        time_optimal:
          $ref: '#/components/schemas/Schedule'
          description: Bang-bang, arriving at t_min, then resting at the target.
    SecondArcBody:
      type: object
      description: 'A second-order arc: constant acceleration `u` from `t_start` to `t_end`.'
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
          description: |-
            The acceleration on this arc (m/s²): a_max, a_min, or between them while the
            axis waits for the others, or 0 on a cruise.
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
    SimulateRequest:
      type: object
      required:
      - x0
      - v0
      - u_max
      properties:
        controller:
          type: string
          description: 'The controller driving the plant: open_loop (the ideal schedule of /solve, played blind), switching_curve (u = −u_max·sign(σ), sampled and held), boundary_layer (u = −u_max·sat(σ/width) with damping), hybrid (the switching law, then critically damped linear feedback within handover_radius), fhan (Han''s discrete time-optimal synthesis).'
          default: switching_curve
          enum:
          - open_loop
          - switching_curve
          - boundary_layer
          - hybrid
          - fhan
        coulomb:
          type: number
          format: double
          description: 'Coulomb friction μ in −μ·sign(v), also the static friction: at rest the mass sticks while |gain·u + disturbance| ≤ μ (m/s²).'
          default: 0.0
          maximum: 1000
          minimum: 0
        delay:
          type: number
          format: double
          description: Measurement delay (s), rounded to whole sample periods.
          default: 0.0
          maximum: 1
          minimum: 0
        disturbance:
          type: number
          format: double
          description: Constant acceleration acting on the plant (m/s²).
          default: 0.0
          maximum: 1000
          minimum: -1000
        duration:
          type: number
          format: double
          description: 'Simulated time (s). Absent: min(2·t_final + 2, 60) with t_final the ideal one.'
          maximum: 60
          minimum: 0.001
        gain:
          type: number
          format: double
          description: 'Actual / assumed authority: the plant receives gain·u.'
          default: 1.0
          maximum: 10
          minimum: 0
        handover_radius:
          type: number
          format: double
          description: Hand-over radius in the (x, v) plane; used by hybrid only.
          default: 0.1
          maximum: 1000
          minimum: 1.0e-6
        noise_std:
          type: number
          format: double
          description: Standard deviation of the Gaussian noise added to the measured x and v.
          default: 0.0
          maximum: 1000
          minimum: 0
        rate_limit:
          type: number
          format: double
          description: 'Largest |du/dt| of the applied control (m/s³). The applied control starts from 0. Absent: no limit.'
          examples:
          - 30.0
          maximum: 1000000000
          minimum: 0.001
        sample_period:
          type: number
          format: double
          description: Controller sampling period h (s); the command is held between samples.
          default: 0.001
          maximum: 1
          minimum: 0.00001
        samples:
          type: integer
          description: Output points, evenly spaced over the duration, both ends included.
          default: 1000
          maximum: 10000
          minimum: 2
        seed:
          type: integer
          description: 'Seed of the noise: the same seed gives the same run.'
          default: 0
          maximum: 9007199254740991
          minimum: 0
        tolerance:
          type: number
          format: double
          description: Radius of the goal region √(x² + v²) ≤ tolerance, for settle_time.
          default: 0.01
          maximum: 1000
          minimum: 1.0e-6
        u_max:
          type: number
          format: double
          description: 'The actuator bound the controller assumes (m/s²): commands lie in [−u_max, u_max].'
          examples:
          - 3.0
          maximum: 1000
          minimum: 0.001
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 2.0
          maximum: 1000
          minimum: -1000
        viscous:
          type: number
          format: double
          description: Viscous friction c in −c·v (1/s).
          default: 0.0
          maximum: 1000
          minimum: 0
        width:
          type: number
          format: double
          description: Boundary-layer width in σ units (m); used by boundary_layer only.
          default: 0.05
          maximum: 1000
          minimum: 1.0e-6
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000
          minimum: -1000
        x_target:
          type: number
          format: double
          description: 'Target position (m): the plant is translation-invariant, so the run is the one to the origin shifted by x_target.'
          default: 0.0
          maximum: 1000
          minimum: -1000
      additionalProperties: false
    Simulation:
      type: object
      description: 'A simulation: columnar samples of equal length and the metrics.'
      required:
      - controller
      - t
      - x
      - v
      - u
      - metrics
      properties:
        controller:
          $ref: '#/components/schemas/ControllerName'
        metrics:
          $ref: '#/components/schemas/SimulationMetrics'
        t:
          type: array
          items:
            type: number
            format: double
          description: Times (s), evenly spaced from 0 to the duration, ascending.
        u:
          type: array
          items:
            type: number
            format: double
          description: |-
            Applied control from each time on (m/s²); at the last time, the one applied
            just before.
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
          description: 'Position at each time (m): the exact simulated state, not an interpolation.'
    SimulationMetrics:
      type: object
      description: |-
        What the simulation measured, on its full resolution (every step), not on the
        returned samples.
      required:
      - switches
      - settle_time
      - final_x
      - final_v
      - overshoot
      - effort
      - ideal_t_final
      - time_penalty
      - duration
      - steps
      - delay_steps
      properties:
        delay_steps:
          type: integer
          format: int64
          description: The measurement delay in sample periods.
          minimum: 0
        duration:
          type: number
          format: double
          description: The simulated time (s).
        effort:
          type: number
          format: double
          description: ∫|u| dt of the applied control (m/s).
          minimum: 0
        final_v:
          type: number
          format: double
          description: Final velocity (m/s).
        final_x:
          type: number
          format: double
          description: Final position (m).
        ideal_t_final:
          type: number
          format: double
          description: Minimum time of the ideal problem (s).
          minimum: 0
        overshoot:
          type: number
          format: double
          description: Largest excursion past the origin on the side away from the ideal approach (m).
          minimum: 0
        settle_time:
          type:
          - number
          - 'null'
          format: double
          description: |-
            First time after which √(x² + v²) ≤ tolerance until the end (s); null if the
            final state is outside.
        steps:
          type: integer
          format: int64
          description: Integration steps (controller updates).
          minimum: 1
        switches:
          type: integer
          format: int64
          description: |-
            Sign changes of the applied control between strictly positive and strictly
            negative (zero has no sign).
          minimum: 0
        time_penalty:
          type:
          - number
          - 'null'
          format: double
          description: |-
            settle_time − ideal_t_final (s); null if never settled. Slightly negative when
            the state enters the goal region before t_final.
    Solution:
      allOf:
      - $ref: '#/components/schemas/CertificateFields'
      - type: object
        required:
        - x0
        - v0
        - u_max
        - u_min
        - x_target
        - v_target
        - v_max
        - v_min
        - case
        - profile
        - t_final
        - t_switch
        - switches
        - switch_times
        - first_control
        - second_control
        - x_switch
        - v_switch
        - arcs
        properties:
          arcs:
            type: array
            items:
              $ref: '#/components/schemas/ArcBody'
            description: Constant-control pieces (at most 4), contiguous from 0 to t_final; empty at the target.
          case:
            $ref: '#/components/schemas/CaseBody'
          first_control:
            type:
            - number
            - 'null'
            format: double
            description: The control from t = 0 (m/s²); null at the target.
          profile:
            type: string
            description: |-
              The pieces' names: rest, bang, bang_bang, bang_coast, coast_bang,
              bang_coast_bang, or brake_then_ and one of those (the start was outside the
              velocity limits), or brake_then_rest.
          second_control:
            type:
            - number
            - 'null'
            format: double
            description: The control after the first switch (m/s²); null when there is no switch.
          switch_times:
            type: array
            items:
              type: number
              format: double
            description: Every instant the control changes (s), ascending.
          switches:
            type: integer
            format: int32
            description: 'Number of control changes: 0, 1 or 2.'
            maximum: 2
            minimum: 0
          switching_curve:
            type: array
            items:
              $ref: '#/components/schemas/ArcBody'
            description: |-
              With curve=true only: the switching curve through the target as arcs, each
              running into the target side from t = 0: the half-parabolas under u_max and
              u_min that end at the target, and coast lines (u = 0) at the velocity limits.
          t_final:
            type: number
            format: double
            description: Minimum time to reach the target (s).
          t_switch:
            type:
            - number
            - 'null'
            format: double
            description: When the control first changes (s); null when it never does.
          u_max:
            type: number
            format: double
          u_min:
            type: number
            format: double
          v0:
            type: number
            format: double
          v_max:
            type:
            - number
            - 'null'
            format: double
            description: Null when there is no velocity limit.
          v_min:
            type:
            - number
            - 'null'
            format: double
            description: Null when there is no velocity limit.
          v_switch:
            type:
            - number
            - 'null'
            format: double
            description: Velocity at the first switch (m/s); null when there is no switch.
          v_target:
            type: number
            format: double
          x0:
            type: number
            format: double
          x_switch:
            type:
            - number
            - 'null'
            format: double
            description: Position at the first switch (m); null when there is no switch.
          x_target:
            type: number
            format: double
      description: 'The time-optimal solution: the inputs echoed, the arcs, and what is read off them.'
    SolveRequest:
      type: object
      required:
      - x0
      - v0
      - u_max
      properties:
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        curve:
          type: boolean
          description: Also answer the switching curve through the target as arcs (switching_curve), for drawing it.
          default: false
        u_max:
          type: number
          format: double
          description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        u_min:
          type: number
          format: double
          description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
          maximum: -1.0e-12
          minimum: -1000000000000
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
          maximum: 1000000000000
          minimum: 1.0e-12
        v_min:
          type: number
          format: double
          description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
          maximum: -1.0e-12
          minimum: -1000000000000
        v_target:
          type: number
          format: double
          description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: Target position (m).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    StartBody:
      type: object
      description: The marked start and its minimum time.
      required:
      - x0
      - v0
      - t_final
      properties:
        t_final:
          type: number
          format: double
          description: Minimum time from the start (s).
        v0:
          type: number
          format: double
        x0:
          type: number
          format: double
    SwitchingArcBody:
      type: object
      description: |-
        One semicircle of the switching curve in the (x, v/ω) plane: centre (x_center, 0),
        radius u_max/ω², on the side where v has the sign of −u.
      required:
      - u
      - x_center
      - radius
      properties:
        radius:
          type: number
          format: double
          description: 'The radius in the (x, v/ω) plane (m): u_max/ω².'
        u:
          type: number
          format: double
          description: The control a path switches to on this semicircle.
        x_center:
          type: number
          format: double
    ThirdArcBody:
      type: object
      description: 'A third-order arc: constant jerk `j` from `t_start` to `t_end`.'
      required:
      - j
      - t_start
      - t_end
      - x_start
      - v_start
      - a_start
      - x_end
      - v_end
      - a_end
      properties:
        a_end:
          type: number
          format: double
        a_start:
          type: number
          format: double
        j:
          type: number
          format: double
          description: |-
            The jerk on this arc (m/s³): ±j_max on the fastest axis, less on one slowed down,
            0 while a limit holds.
        t_end:
          type: number
          format: double
        t_start:
          type: number
          format: double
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
    Trajectory:
      allOf:
      - $ref: '#/components/schemas/CostateColumns'
      - type: object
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
            description: Times (s), from 0 to t_final, ascending, every arc boundary included.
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
      description: |-
        A sampled trajectory: columnar arrays of equal length, the solution, and the
        switching curve over the trajectory's extent.
    TrajectoryRequest:
      type: object
      required:
      - x0
      - v0
      - u_max
      properties:
        certificate:
          type: boolean
          description: 'Also answer the maximum principle''s certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.'
          default: false
        format:
          type: string
          description: json, or csv (header t,x,v,u, one row per sample).
          default: json
          enum:
          - json
          - csv
        samples:
          type: integer
          description: Number of evenly spaced samples over [0, t_final]; every arc boundary (the switch instants) is added when it is not one of them.
          default: 200
          maximum: 10000
          minimum: 2
        u_max:
          type: number
          format: double
          description: 'Upper control bound u_max (m/s²): the largest push, > 0.'
          examples:
          - 3.0
          maximum: 1000000000000
          minimum: 1.0e-12
        u_min:
          type: number
          format: double
          description: 'Lower control bound u_min (m/s²), < 0: the strongest push the other way. Absent: −u_max (symmetric bounds).'
          maximum: -1.0e-12
          minimum: -1000000000000
        v0:
          type: number
          format: double
          description: Initial velocity v0 (m/s).
          examples:
          - 2.0
          maximum: 1000000000000
          minimum: -1000000000000
        v_max:
          type: number
          format: double
          description: 'Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first. Absent: no velocity limit.'
          maximum: 1000000000000
          minimum: 1.0e-12
        v_min:
          type: number
          format: double
          description: 'Lower velocity limit v_min (m/s), < 0; only together with v_max. Absent: −v_max; allowed only with v_max.'
          maximum: -1.0e-12
          minimum: -1000000000000
        v_target:
          type: number
          format: double
          description: 'Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.'
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
        x0:
          type: number
          format: double
          description: Initial position x0 (m).
          examples:
          - 8.0
          maximum: 1000000000000
          minimum: -1000000000000
        x_target:
          type: number
          format: double
          description: Target position (m).
          default: 0.0
          maximum: 1000000000000
          minimum: -1000000000000
      additionalProperties: false
    VerifiedBody:
      type: object
      description: Whether a receipt is genuine, and what it says.
      required:
      - valid
      properties:
        claims:
          type: object
          description: |-
            The receipt's claims (`iss`, `code`, `seed`, `score`, `max`, `iat`) when it is
            genuine.
        valid:
          type: boolean
    ZvShapedBody:
      type: object
      description: The plain move passed through a zero-vibration input shaper.
      required:
      - t_final
      properties:
        t_final:
          type: number
          format: double
          description: The plain move's time plus half a sway period, π/ω (s).
tags:
- name: solver
  description: 'The double integrator ẍ = u: the exact time-optimal solution, its trajectory, the time-to-go field and the other criteria'
- name: jerk
  description: Jerk-limited time-optimal motion (the triple integrator)
- name: oscillator
  description: 'The harmonic oscillator x'''' + ω²x = u: more switches the farther from rest'
- name: crane
  description: 'The swing-free crane: a trolley with a pendulum load, moved from rest to rest with no sway'
- name: axes
  description: 'Many axes at once: time-optimal motion of 1 to 16 axes, each a double integrator or jerk-limited, timed together (time or phase synchronization) or each alone'
- name: figures
  description: Every model's charts as SVG or PNG, at an address that names the problem
- name: simulation
  description: 'The real-world simulator: the ideal control against friction, delay, noise and a sampled controller'
- name: embedding
  description: oEmbed, for sites that embed the page
- name: service
  description: Whether the server is up
