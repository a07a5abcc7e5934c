$schema: https://json-schema.org/draft/2020-12/schema
title: cutterdyn configuration
description: The single source of truth for what a cutterdyn config may contain. Checks that a schema cannot express
  (a range's lower bound below its upper bound, L > H, names that must refer to a defined scenario) are made in
  cutterdyn.pipeline.config.
type: object
additionalProperties: false
required: [run, scenarios]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  copper_law:
    type: object
    additionalProperties: false
    required: [R_ref]
    properties:
      R_ref:
        $ref: '#/$defs/positive'
        description: the winding's resistance [ohm] at T_ref
      T_ref:
        type: number
        minimum: -273.15
        description: reference temperature [deg C]
      alpha_Cu:
        $ref: '#/$defs/positive'
        description: temperature coefficient of resistance [1/K]
  number: {type: number}
  span:
    type: number
    exclusiveMinimum: 0
    maximum: 100000
    description: a time span [s], at most 1e5 s
  range:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  parameters:
    type: object
    description: The paper's parameters, and (checked in cutterdyn.pipeline.scenarios) those the scenario's controller
      law adds, each a number.
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_]*(?!\n)$'}
    additionalProperties:
      $ref: '#/$defs/number'
      description: a parameter's value (a configured model's, or one a controller law adds)
    properties:
      R:
        $ref: '#/$defs/positive'
        description: stator phase resistance [ohm]
      L:
        $ref: '#/$defs/positive'
        description: phase self-inductance [H]
      H:
        $ref: '#/$defs/number'
        description: phase mutual inductance [H]
      K:
        $ref: '#/$defs/positive'
        description: shaft torsional stiffness [N m/rad]
      J1:
        $ref: '#/$defs/positive'
        description: rotor moment of inertia [kg m^2]
      J2:
        $ref: '#/$defs/positive'
        description: driven-side moment of inertia [kg m^2]
      psi_f:
        $ref: '#/$defs/positive'
        description: permanent-magnet flux linkage [Wb]
      C:
        $ref: '#/$defs/number'
        description: shaft viscous damping [N m s/rad]
      kappa:
        $ref: '#/$defs/number'
        description: constant friction torque [N m]
      gamma:
        $ref: '#/$defs/number'
        description: linear friction coefficient [N m s/rad]
      chi:
        $ref: '#/$defs/number'
        description: quadratic friction coefficient [N m s^2/rad^2]
      T_L:
        $ref: '#/$defs/number'
        description: load torque on theta2 [N m]
      u_d: {$ref: '#/$defs/number', description: 'd-axis voltage [V]'}
      u_q: {$ref: '#/$defs/number', description: 'q-axis voltage [V]'}
      Kc:
        $ref: '#/$defs/number'
        description: linear speed-feedback gain [V s/rad]
      Kn:
        $ref: '#/$defs/number'
        description: cubic speed-feedback gain [V s^3/rad^3]
  provenance_entry:
    type: object
    additionalProperties: false
    required: [origin]
    properties:
      origin:
        enum: [paper, choice, fit]
        description: paper (stated by the paper), choice (ours, where the paper is silent) or fit (a calibration's)
      note:
        type: string
        description: where in the paper, or why this value
    description: one parameter's provenance
properties:
  title:
    type: string
    description: the run's title, shown at the top of the report
  run:
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: array
        minItems: 1
        items: {type: string}
        description: scenarios every stage is run for
      variants:
        type: array
        minItems: 1
        items: {enum: [derived, printed]}
        description: model variants every stage is run for
      calibrations:
        type: array
        items: {type: string}
        uniqueItems: true
        description: calibrations fitted (under both variants) and compared; default, every configured one. A calibration
          run as a scenario must be listed.
      strict_environment:
        type: boolean
        description: stop before any rule when a locked package (requirements.lock) runs at another version; by
          default each difference is a one-line warning and the report's provenance lists them
      claims_scenario:
        type: string
        description: the scenario (one of run.scenarios) whose results the claims table judges; default, the first
      detail:
        enum: [report, all]
        description: 'the scenarios whose design chart, chi sweep, basins and case figures are computed: the report''s
          (claims_scenario, the only one the report shows them for; default) or every run scenario'
    description: 'what the run computes: its scenarios, and for the paper''s model its variants and calibrations'
    $comment: variants is required too, but for a study (checked in cutterdyn.pipeline.config)
  scenarios:
    type: object
    minProperties: 1
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_-]*(?!\n)$'}
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        title:
          type: string
          description: a title for the report (default, the scenario's name)
        description:
          type: string
          description: a line saying what the scenario is, for the report
        base:
          type: string
          description: another scenario whose parameters this one starts from
        parameters: {$ref: '#/$defs/parameters'}
        model:
          type: string
          description: 'a model of models: (absent: the paper''s); the scenario''s parameters then override that
            model''s defaults'
        continuation_parameter:
          type: string
          description: the parameter of the scenario's model continued (R for the paper's model)
        equilibrium_seed:
          type: array
          items: {type: number}
          description: a state near the operating equilibrium at the continuation range's lower end (or at
            equilibrium_seed_at)
        equilibrium_seed_at:
          type: number
          description: the continuation parameter's value equilibrium_seed is given at, inside the range (default
            its lower end); its equilibrium's branch is followed from there to the lower end, through its folds
        range:
          $ref: '#/$defs/range'
          description: the range of the continuation parameter a study's stages analyse
        gains:
          type: array
          items: {type: string}
          description: the parameters a controller design chart may step
        temperature:
          $ref: '#/$defs/copper_law'
          description: where the continuation parameter is a winding's resistance, its copper law R(T) = R_ref (1 +
            alpha_Cu (T - T_ref)), by which each crossing is also a critical winding temperature and the diagram and
            design chart carry a temperature axis
        chart:
          type: object
          additionalProperties: false
          required: [y, y_range]
          description: a study scenario's design chart over (its continuation parameter, y), held at its value (default,
            the model's first other parameter)
          properties:
            y:
              type: string
              description: the parameter stepped along the chart's vertical axis (one of the scenario's gains, where
                it names them)
            y_range: {$ref: '#/$defs/range', description: 'the y window [lo, hi]'}
            held:
              type: string
              description: the parameter held at the scenario's value (default, the model's first other than the
                continued one and y)
            n_y:
              type: integer
              minimum: 2
              maximum: 400
              description: y values of the grid
            n_x:
              type: integer
              minimum: 10
              maximum: 2000
              description: values of the continuation parameter in the grid
            check_n_y:
              type: integer
              minimum: 0
              maximum: 50
              description: 'y values at which every region is checked by simulation (0: none)'
            t_end:
              $ref: '#/$defs/span'
              description: span of each check simulation
        calibration:
          type: object
          additionalProperties: false
          required: [free, targets]
          description: a study scenario's parameters that its paper leaves unstated, fitted by bounded least squares
            from several starts to its crossing claims (cutterdyn.claims.model_calibration); the scenario's other
            claims are judged at the fit
          properties:
            free:
              type: object
              minProperties: 1
              additionalProperties:
                $ref: '#/$defs/range'
                description: a fitted parameter's bounds [lo, hi]
              description: each fitted parameter's bounds [lo, hi]
            targets:
              type: array
              minItems: 1
              items: {type: string}
              description: ids of the scenario's crossing claims fitted to
            starts:
              type: integer
              minimum: 1
              maximum: 1000
              description: 'starts: the scenario''s values, then a Latin hypercube (default 4)'
            seed:
              type: integer
              minimum: 0
              description: seed of the Latin hypercube of starts
        sweep:
          type: object
          additionalProperties: false
          required: [parameter, range]
          description: 'a study scenario''s sweep of one parameter (one the paper leaves unstated, say): at each
            of n values over range the scenario is analysed again and its crossing and criticality claims judged,
            each change of verdict refined by bisection (cutterdyn.claims.model_sweep)'
          properties:
            parameter:
              type: string
              description: a parameter of the scenario's model other than the continued one
            range:
              $ref: '#/$defs/range'
              description: the swept parameter's range [lo, hi]
            n:
              type: integer
              minimum: 2
              maximum: 2000
              description: grid values (default 41)
        controller:
          type: object
          additionalProperties: false
          description: 'The scenario''s own feedback law in place of eq (26) (absent: the paper''s), parsed safely
            by cutterdyn.model.expressions; inherited through base.'
          properties:
            u_q:
              type: string
              description: the q-axis voltage, an expression in the states and parameters, e.g. Kc*omega1 + Kd*(omega1
                - omega2)
            parameters:
              type: object
              propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_]*(?!\n)$'}
              additionalProperties: {type: number, description: a law parameter's default value}
              description: the law's own parameters with their default values (scenarios and --set override them)
            states:
              type: object
              propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_]*(?!\n)$'}
              additionalProperties:
                type: string
                description: a controller state's right-hand side, an expression in the states and parameters
              description: the controller's own states, name to right-hand side (e.g. a PI integrator)
        load:
          type: string
          description: the load torque on the drum in place of eq (17)'s kappa + gamma*omega2 + chi*omega2**2 +
            T_L, an expression in the states and parameters; inherited through base
        provenance:
          type: object
          description: where each parameter's value comes from, by parameter name (shown in the report)
          propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_]*(?!\n)$'}
          additionalProperties: {$ref: '#/$defs/provenance_entry'}
      if:
        not:
          anyOf:
          - {required: [base]}
          - {required: [model]}
      then:
        required: [parameters]
        properties:
          parameters:
            required: [R, L, H, K, J1, J2, psi_f, C, kappa, gamma, chi, T_L, u_d, u_q, Kc, Kn]
      description: one scenario
      $comment: A scenario that starts from no other, and is of the paper's model, must give every parameter.
    description: named parameter sets; a scenario of the paper's model gives every parameter (or a base to start
      from), one of a configured model (model:) overrides that model's defaults
  claims:
    type: array
    description: A study's claims (a config whose run.scenarios are of configured models), each judged against what
      the study's stages compute (cutterdyn.claims.study); the paper's claims are the package's.
    items:
      type: object
      additionalProperties: false
      required: [id, text, scenario, measure, value]
      properties:
        id:
          type: string
          pattern: ^[A-Za-z0-9][A-Za-z0-9_.-]*(?!\n)$
          description: a unique id (letters, digits, _ . -)
        text:
          type: string
          description: the claim as the paper (or the study's source) states it
        source:
          type: string
          description: where it is stated (a section, an equation, a figure)
        scenario:
          type: string
          description: the run scenario the claim is judged on
        measure:
          enum: [crossing, criticality, outcome]
          description: 'crossing: the value of the continuation parameter at a crossing of the given kind nearest
            value; criticality: that of the Hopf point nearest at; outcome: the classified outcome of the simulated
            case named by case (decays, limit_cycle, diverges, chaotic by a positive largest Lyapunov exponent,
            other)'
        case:
          type: string
          description: 'outcome: the case (cases:) whose outcome is claimed'
        kind:
          enum: [static, hopf]
          description: 'crossing: the crossing''s kind, hopf (a pair of eigenvalues; the default) or static (a zero eigenvalue)'
        value:
          type: [number, string]
          description: 'the claimed value: a number (crossing), subcritical/supercritical/degenerate (criticality),
            an outcome (outcome)'
        tolerance:
          type: number
          minimum: 0
          description: 'crossing: the absolute tolerance of the claimed value (default 1e-3 of it)'
        at:
          type: number
          description: 'criticality: the value of the continuation parameter the Hopf point meant is nearest
            (default, the first Hopf point)'
      allOf:
      - if:
          properties:
            measure: {const: crossing}
        then:
          properties:
            value: {type: number}
      - if:
          properties:
            measure: {const: criticality}
        then:
          properties:
            value: {enum: [subcritical, supercritical, degenerate]}
      - if:
          properties:
            measure: {const: outcome}
        then:
          properties:
            value: {enum: [decays, limit_cycle, diverges, chaotic, other]}
      description: one claim
      $comment: 'The claimed value is of the measure''s kind: a number, a criticality, an outcome.'
  uncertainty:
    type: object
    additionalProperties: false
    required: [n, chunks, scenarios]
    description: 'Sampled parameters of run scenarios (cutterdyn.uncertainty): each sample''s linear and l1 claims
      judged, the verdict probabilities and Sobol'' indices (SALib) over a scrambled Sobol'' design of n (D + 2)
      samples, in chunks jobs. A configured model''s scenario (a study''s) is sampled in one job: each sample''s
      crossings in its continuation parameter and l1, its crossing and criticality claims judged (results/study/<scenario>/uncertainty/).'
    properties:
      n:
        type: integer
        minimum: 8
        maximum: 1048576
        description: the Sobol' base size (a power of 2)
      chunks:
        type: integer
        minimum: 1
        maximum: 10000
        description: jobs the samples are split into (the paper's scenarios; a study's are sampled in one job)
      seed:
        type: integer
        minimum: 0
        description: the Sobol' design's scrambling seed
      bistable:
        type: object
        additionalProperties: false
        required: [n]
        description: 'The bistable interval R0* < R < R_LPC at each Kn (default: nonlinear.Kn) (the controlled system
          at the nonlinear claims'' Kc), from the first fold of the cycles born at the boundary Hopf point, over
          a second, smaller Sobol'' design of n (D + 2) samples (a fold costs tens of milliseconds a sample, the
          other measures a few): P(bistable), the widths'' Sobol'' indices, and P(bistable) over the winding temperature.'
        properties:
          n:
            type: integer
            minimum: 2
            maximum: 1048576
            description: the bistable design's Sobol' base size (a power of 2)
          Kn:
            type: array
            minItems: 1
            items: {type: number}
            description: 'the cubic gains of the intervals (default: nonlinear.Kn, the nonlinear claims'' gains)'
      figure_cases:
        type: object
        additionalProperties: false
        required: [n]
        description: 'Opt-in: every figure claim judged at each sample of a third, smaller Sobol'' design of n (D
          + 2) samples, its cases simulated as one batch per case (the chi sweep''s route): a few seconds of simulated
          drive per case and sample.'
        properties:
          n:
            type: integer
            minimum: 2
            maximum: 1048576
            description: the figure-case design's Sobol' base size (a power of 2)
      scenarios:
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [parameters]
          properties:
            variant:
              enum: [derived, printed]
              description: 'the model variant sampled (default: a calibration''s own, else the first of run.variants)'
            parameters:
              type: object
              minProperties: 1
              additionalProperties:
                type: object
                minProperties: 1
                maxProperties: 1
                description: 'one of {uniform: [lo, hi]}, {normal: [mean, sd]}, {log_uniform: [lo, hi]}, {tolerance:
                  r} (within ±r of the scenario''s value) or {from_fit: calibration}'
                properties:
                  uniform:
                    type: array
                    items: {type: number}
                    description: uniform over [lo, hi]
                  normal:
                    type: array
                    items: {type: number}
                    description: normal of [mean, sd]
                  log_uniform:
                    type: array
                    items: {type: number}
                    description: log-uniform over [lo, hi], 0 < lo < hi
                  tolerance:
                    type: number
                    description: uniform within ±r (relative) of the scenario's value
                  from_fit:
                    type: string
                    description: a calibration (calibrations:) whose fit's covariance the parameter is drawn from, jointly with the others it fits
              description: each sampled parameter and its distribution
          description: one sampled scenario
        description: the sampled scenarios, by name (each a run scenario or calibration)
  comparisons:
    type: object
    description: 'A study''s comparisons of two models of one system, by name (the study''s counterpart of the paper''s
      erratum): the second scenario''s model''s state equations audited against the first''s, and every crossing
      and criticality claim of either scenario judged under both (cutterdyn.stages.compare_models).'
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_-]*(?!\n)$'}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [scenarios]
      properties:
        title: {type: string, description: a title for the report}
        scenarios:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string}
          description: two run scenarios, of two models with the same states
      description: one comparison
  cases:
    type: object
    description: 'A study''s simulated cases, by name: each a trajectory of a run scenario''s model with its continuation
      parameter at at, from the deviation x0 of the scenario''s equilibrium there, classified (chaos among the outcomes)
      and drawn in the report (cutterdyn.stages.simulate_case).'
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_-]*(?!\n)$'}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [scenario, at, x0]
      properties:
        title:
          type: string
          description: a title for the report (default, the case's name)
        caption: {type: string, description: a caption under its figure}
        scenario:
          type: string
          description: the run scenario whose model is simulated
        at:
          type: number
          description: the continuation parameter's value of the case
        x0:
          type: [number, array]
          items: {type: number}
          description: the initial deviation from the scenario's equilibrium at at (a number for every state)
        t_end:
          $ref: '#/$defs/span'
          description: the case's time span (default 200)
        n_out:
          type: integer
          minimum: 100
          maximum: 200000
          description: samples of the trajectory (default simulation.n_out)
        basins:
          type: object
          additionalProperties: false
          description: 'the case''s basins of attraction: the outcome from every point of an n x n grid of deviations
            of two states (default, the phase portrait''s) over +-extent about the case''s equilibrium, the others
            at it, each integrated for the case''s t_end (cutterdyn.stages.case_basins)'
          properties:
            states:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: string}
              description: the grid's two states (default, the phase portrait's)
            extent:
              type: number
              exclusiveMinimum: 0
              description: the grid's half width (default 1)
            n:
              type: integer
              minimum: 2
              maximum: 201
              description: grid points a side (default 21)
        phase:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string}
          description: the two states of the phase portrait (default, the first two)
      description: one case
  models:
    type: object
    description: Models of the config's own, by name, each given by its state equations (equations:, parsed safely
      by cutterdyn.model.configured) or by its energies (energies:, derived by the Lagrange-Maxwell equations in
      cutterdyn.model.derivation.energies); a scenario names one with model:.
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_]*(?!\n)$'}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [states, parameters]
      properties:
        title:
          type: string
          description: a title for the report (default, the model's name)
        description:
          type: string
          description: a line saying what the model is, for the report
        states:
          type: [array, object]
          minProperties: 1
          minItems: 1
          additionalProperties:
            type: [string, number]
            description: by energies, a state's expression in the coordinates and rates
          description: 'by equations, the list of state names; by energies, each state to its expression in the
            coordinates and rates (e.g. alpha: theta1 - theta2)'
        parameters:
          type: object
          minProperties: 1
          additionalProperties: {type: number, description: a parameter's default value}
          description: each parameter and its default value (the first is continued unless a scenario says otherwise)
        equations:
          type: object
          additionalProperties:
            type: string
            description: a state's right-hand side (smooth in the states to third order)
          description: 'by equations: each state to its right-hand side, an expression in the states and parameters'
        coordinates:
          type: object
          minProperties: 1
          additionalProperties:
            type: string
            description: a coordinate's rate's name (an angle's speed, a charge's current)
          description: by energies, each generalized coordinate to the name of its rate
        energies:
          type: object
          additionalProperties: false
          properties:
            kinetic: {type: string, description: the kinetic energy E}
            potential: {type: string, description: the potential energy V}
            magnetic: {type: string, description: the magnetic co-energy}
            dissipation:
              type: string
              description: the Rayleigh dissipation function
            forces:
              type: object
              additionalProperties: {type: string, description: a coordinate's generalized force}
              description: each coordinate's generalized force (0 where none is given)
          description: 'by energies: the parts of the Lagrangian L = E + W - V, the dissipation and the forces,
            expressions in the coordinates, rates and parameters'
        transform:
          type: object
          additionalProperties: false
          required: [rates, to]
          description: 'new rates v'' = T v of some rates: park (an angle, the power-invariant transform of eq (16))
            or matrix (rows of expressions); their equations premultiplied by T^-T'
          properties:
            park:
              type: string
              description: the angle of the power-invariant Park transform of eq (16) (three rates to d, q, 0)
            matrix:
              type: array
              items:
                type: array
                items: {type: [string, number]}
              description: T as rows of expressions in the coordinates and parameters (invertible)
            rates:
              type: array
              items: {type: string}
              description: the rates transformed
            to:
              type: array
              items: {type: string}
              description: the new rates' names, one per rate transformed
            forces:
              type: object
              additionalProperties:
                type: string
                description: a new rate's force, an expression
              description: 'each new rate''s generalized force (the work of the old forces: Q v = Q'' v'')'
            held:
              type: array
              items: {type: string}
              description: new rates held at zero, their equations dropped
        measured_state:
          type: string
          description: the state whose amplitude sizes a cycle (default, the first)
        units:
          type: object
          additionalProperties: {type: string, minLength: 1, description: a state's unit (e.g. A, rad/s)}
          description: 'each state to its unit, named with its amplitudes in the notes (e.g. {I_q: A, omega1:
            rad/s}); a state not named has none'
      description: one model, by its equations or by its energies
  calibrations:
    type: object
    propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_-]*(?!\n)$'}
    description: Fits of free parameters to the paper's reported numbers; each calibration is usable as a scenario
      by name (its base scenario with the fitted values).
    additionalProperties:
      type: object
      additionalProperties: false
      required: [base, variant, free, targets]
      properties:
        title: {type: string, description: a title for the report}
        base:
          type: string
          description: the scenario supplying every parameter not fitted
        variant:
          enum: [derived, printed]
          description: the variant whose fit gives the scenario of this name its parameters; every calibration is
            fitted anew under both variants, with the same targets
        free:
          type: object
          minProperties: 1
          additionalProperties: false
          properties:
            R: {$ref: '#/$defs/range', description: 'bounds of R [ohm]'}
            L: {$ref: '#/$defs/range', description: 'bounds of L [H]'}
            H: {$ref: '#/$defs/range', description: 'bounds of H [H]'}
            K: {$ref: '#/$defs/range', description: 'bounds of K [N m/rad]'}
            J1: {$ref: '#/$defs/range', description: 'bounds of J1 [kg m^2]'}
            J2: {$ref: '#/$defs/range', description: 'bounds of J2 [kg m^2]'}
            psi_f: {$ref: '#/$defs/range', description: 'bounds of psi_f [Wb]'}
            C: {$ref: '#/$defs/range', description: 'bounds of C [N m s/rad]'}
            gamma:
              $ref: '#/$defs/range'
              description: bounds of gamma [N m s/rad]
          description: each fitted parameter's bounds [lo, hi]
        targets:
          type: array
          minItems: 1
          items: {type: string}
          description: ids of the claims fitted (numeric stability claims)
        held_out:
          type: array
          items: {type: string}
          description: ids of the claims predicted, not fitted (default, every other stability claim)
        starts:
          type: integer
          minimum: 1
          maximum: 1000
          description: 'starts of the least-squares fit: the base scenario''s values, then a Latin hypercube'
        seed:
          type: integer
          minimum: 0
          description: seed of the Latin hypercube of starts
        admissible_only:
          type: boolean
          description: restrict the fit to physically admissible values (C >= 0, gamma <= 0)
      description: one calibration
  nonlinear:
    type: object
    additionalProperties: false
    properties:
      Kn:
        type: array
        items: {type: number}
        minItems: 1
        description: cubic feedback gains at which l1 and Psi are computed for the controlled system
      normal_form:
        type: object
        additionalProperties: false
        properties:
          Kc:
            type: number
            description: linear gain whose boundary Hopf point the normal form is taken at
          Kn:
            type: number
            description: cubic gain the coefficients are evaluated at
          eta:
            type: array
            items: {type: number}
            description: offsets R - R0* at which the limit-cycle amplitude is predicted
        description: where the third-order normal form is taken
    description: 'the paper''s nonlinear stage: l1, Psi and the normal form of the controlled system'
  basins:
    type: object
    additionalProperties: false
    required: [case]
    properties:
      case:
        type: string
        description: the figure case whose initial conditions are varied (the bistable case)
      n:
        type: integer
        minimum: 3
        maximum: 1000
        description: grid points per axis
      extent:
        $ref: '#/$defs/positive'
        description: half-width of the slice, per unit of sqrt(n) along each axis
      rtol:
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
        description: relative tolerance of the batched adaptive integrator on the deviation (default 1e-7)
      paper_ic:
        type: array
        items: {type: number}
        description: the paper's initial deviations (all states equal), marked on the map (default none) (default
          none)
    description: 'the paper''s basins of attraction: the outcome over a grid of initial deviations about the bistable
      case'
  chart:
    type: object
    additionalProperties: false
    description: the controller design chart over (x, y) at each of at_values of the held parameter at (by default
      (R, Kn) at the given Kc)
    properties:
      x:
        type: string
        description: the parameter continued along the chart's horizontal axis (default R)
      y:
        type: string
        description: the parameter stepped along its vertical axis (default Kn)
      at:
        type: string
        description: the parameter held at each chart's value (default Kc)
      at_values:
        type: array
        minItems: 1
        items: {type: number}
        description: the held parameter's values, one chart each (required where at is not Kc; for Kc the default
          is the scenario's own value)
      x_range:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number}
        description: 'the x window (x = R: stability.R_range)'
      y_range:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number}
        description: the y window
      at_range:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number}
        description: 'the window of the Hopf curve continued in (x, held) (held = Kc: stability.map.Kc_range)'
      n_y:
        type: integer
        minimum: 2
        maximum: 400
        description: y values of the grid
      n_x:
        type: integer
        minimum: 2
        maximum: 10000
        description: x values of the grid
      check_n_y:
        type: integer
        minimum: 0
        maximum: 100
        description: y values at which every region is checked by simulation
      t_end:
        $ref: '#/$defs/span'
        description: span of each check simulation [s]
  continuation:
    type: object
    additionalProperties: false
    properties:
      max_steps:
        type: integer
        minimum: 1
        maximum: 100000
        description: safety limit of points per cycle branch; reaching it ends the branch as incomplete
      amplitude_max:
        $ref: '#/$defs/positive'
        description: largest state amplitude at which a branch stops
      ds_max:
        $ref: '#/$defs/positive'
        description: largest cycle step, in scaled arclength (by collocation, for up to five states; a larger model's cap is sqrt((n + 2)/7) times this, the same relative change per state, as AUTO-07p's cross-check runs' caps are)
      period_max_factor:
        $ref: '#/$defs/positive'
        description: period bound in multiples of the Hopf period
      homoclinic_factor:
        $ref: '#/$defs/positive'
        description: 'a branch whose period passes this many Hopf periods and doubles while R stays within 1e-4
          of the range (collocation; shooting: grows by 10 % while R settles to 1e-9), the orbit near a saddle equilibrium,
          ends at a homoclinic orbit (HOM)'
      engine:
        enum: [collocation, shooting]
        description: 'how cycles are continued: orthogonal collocation (the default) or single shooting'
      ntst:
        type: integer
        minimum: 4
        maximum: 10000
        description: 'collocation: mesh intervals of each cycle (AUTO''s NTST)'
      ncol:
        type: integer
        minimum: 2
        maximum: 7
        description: 'collocation: Gauss points per interval, the polynomials'' degree (AUTO''s NCOL)'
      adapt:
        type: integer
        minimum: 0
        maximum: 1000
        description: 'collocation: the mesh is adapted every this many steps, 0 never (AUTO''s IAD)'
      ntst_max:
        type: integer
        minimum: 4
        maximum: 100000
        description: 'collocation: the mesh is doubled, up to this many intervals, where the trivial multiplier''s
          error passes precision'
      precision:
        $ref: '#/$defs/positive'
        description: 'collocation: the trivial multiplier''s error past which the mesh is doubled'
      precision_max:
        $ref: '#/$defs/positive'
        description: 'collocation: a special point is reported only on an orbit whose trivial multiplier is this
          close to 1'
      max_branches:
        type: integer
        minimum: 1
        maximum: 1000
        description: 'collocation: cycle branches of one picture, those switched onto at branch points and period
          doublings included'
      switches_per_branch:
        type: integer
        minimum: 0
        maximum: 1000
        description: 'collocation: the first this many branch points and period doublings of each cycle branch are
          followed onto the families there (0: none)'
      branches:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [system]
          properties:
            system:
              enum: [original, controlled]
              description: the original system (Kc = Kn = 0) or the controlled one
            Kc:
              type: number
              description: linear feedback gain (controlled)
            Kn: {type: number, description: cubic feedback gain (controlled)}
          description: 'one picture: a system at its gains'
        description: the paper's systems and gains whose pictures are continued
    description: continuation of equilibria and cycles, and the cycles' engine (collocation or shooting), for the paper's stages and a study's alike
  simulation:
    type: object
    additionalProperties: false
    properties:
      bound:
        $ref: '#/$defs/positive'
        description: '|x - x_eq| at which a trajectory has diverged'
      t_end: {$ref: '#/$defs/span', description: 'default time span [s]'}
      h:
        $ref: '#/$defs/positive'
        description: RK4 step of the figure cases [s] (reduced for a fast equilibrium)
      rtol:
        $ref: '#/$defs/positive'
        description: solve_ivp reference tolerance (tests, benchmarks)
      atol:
        $ref: '#/$defs/positive'
        description: solve_ivp reference tolerance (tests, benchmarks)
      n_out:
        type: integer
        minimum: 100
        maximum: 1000000
        description: samples of each trajectory written
      window:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        description: the fraction of the span in each of the windows compared to classify an outcome
      cycle_tol:
        $ref: '#/$defs/positive'
        description: relative change of the oscillation's amplitude between windows below which it is a cycle
      decay_tol:
        $ref: '#/$defs/positive'
        description: final deviation, relative to the initial, below which the trajectory has decayed
      chaos_test:
        type: boolean
        description: test every oscillating trajectory for chaos, by its largest Lyapunov exponent from the variational
          equations (outcome chaotic; the summary gets lyapunov_exponent and its standard error); off by default,
          for the exponent's cost
      chi_sweep:
        type: object
        additionalProperties: false
        properties:
          range: {$ref: '#/$defs/range', description: 'the chi range [lo, hi]'}
          n:
            type: integer
            minimum: 2
            maximum: 10000
            description: chi values of the grid
          rtol:
            type: number
            exclusiveMinimum: 0
            maximum: 0.01
            description: relative tolerance of the batched adaptive integrator on the deviation (default 1e-7)
          bisect:
            type: integer
            minimum: 0
            maximum: 40
            description: bisections refining each change of a figure claim's verdict between grid points (default
              8)
        description: 'the sweep of the unstated quadratic friction chi: each figure claim judged at each chi'
      cases:
        type: object
        propertyNames: {pattern: '^[A-Za-z][A-Za-z0-9_-]*(?!\n)$'}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [system, R, x0]
          properties:
            figure:
              type: integer
              description: the paper's figure number it reproduces
            system:
              enum: [original, controlled]
              description: the original or the controlled system
            R:
              $ref: '#/$defs/positive'
              description: stator resistance [ohm]
            Kc:
              type: number
              description: linear feedback gain (controlled)
            Kn: {type: number, description: cubic feedback gain (controlled)}
            x0:
              oneOf:
              - {type: number}
              - type: array
                items: {type: number}
                minItems: 4
                maxItems: 5
              description: initial deviation from the equilibrium (a number for every state, or one per state)
            t_end:
              $ref: '#/$defs/span'
              description: the case's time span (default simulation.t_end)
            caption: {type: string, description: the paper's caption}
          description: one figure case
        description: the paper's figure cases, by name
    description: simulation of the figure cases and the classification of their outcomes
  temperature:
    $ref: '#/$defs/copper_law'
    description: copper law R(T) = R_ref (1 + alpha_Cu (T - T_ref)) mapping each stability boundary to a winding
      temperature
  stability:
    type: object
    additionalProperties: false
    properties:
      R_range:
        $ref: '#/$defs/range'
        description: resistance range [ohm] searched for losses of stability
      Kc:
        type: array
        items: {type: number}
        minItems: 1
        description: linear feedback gains at which the Hopf point is located
      n_grid:
        type: integer
        minimum: 10
        maximum: 100000
        description: R grid points on which sign changes are bracketed
      equilibrium_omega_range:
        $ref: '#/$defs/range'
        description: speed range [rad/s] searched for equilibria
      map:
        type: object
        additionalProperties: false
        properties:
          Kc_range:
            $ref: '#/$defs/range'
            description: the Kc window of the map and of the design chart's Hopf curve in (R, Kc) (default from
              0 to the larger of 2.5 and the largest stability.Kc)
          n_R:
            type: integer
            minimum: 5
            maximum: 2000
            description: R values of the map's grid
          n_Kc:
            type: integer
            minimum: 2
            maximum: 2000
            description: Kc values of the map's grid
        description: the stability map over (R, Kc)
      gain_search:
        type: object
        additionalProperties: false
        description: the Hopf search over each gain (the controller's, a law's), at each R, the other parameters
          at the scenario's values
        properties:
          R:
            type: array
            minItems: 1
            items: {$ref: '#/$defs/positive'}
            description: 'the resistances [ohm] at which each gain is searched (default: the scenario''s R)'
          ranges:
            type: object
            additionalProperties: {$ref: '#/$defs/range', description: 'a gain''s range [lo, hi]'}
            description: 'each searched gain and its range, e.g. {Kc: [0.0, 2.5]}'
    description: 'the paper''s linear stage: the search for losses of stability over R and the stability map'
