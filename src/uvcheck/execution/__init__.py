"""The runtime: policies, the world as the robot meets it, controllers and their execution.

Beside the compiler, not inside it: nothing here compiles text. It takes a compiled model
(`uvcheck.compiler.build`) and the engine's solutions and turns them into what a robot runs
and what a run earns:

- `policies`: the optimal policy of a compiled model (a choice per time step and
  configuration) and the randomised mixture a constrained query returns;
- `policy_file`: policies as CSV/JSON text and back;
- `world`, `simulator`: the world model (I-AD-FN, the most detailed planning model) and its
  simulation from the mission's own distributions;
- `controllers`: a policy of any planning model translated into world actions, and the
  baseline;
- `evaluate`: the simulator adapter and the exact value of a controller in the world.
"""
