"""RodLoad: a third-party load on the servo's rod, exported with PythonFMU (not build-fmu).

Force-out, position-and-velocity-in (the OSP linear mechanical port pattern):

    F_load = k (x - x0) + c v                          spring-damper on the rod
           + max(0, k_c (x - x_c) + c_c v)  if x > x_c  press contact beyond x_c

F_load is the force the load exerts against the rod (the plant's input d of model.md [M1]:
m x'' = A PL - b x' - d), in N. Contact only pushes (never pulls). The output has direct
feedthrough from x and v: it is computed whenever it is read. The FMU also integrates the
work done on the load, E_load = int F_load v dt (J), over each step with the inputs held.

Units: x, x0, x_c in m; v in m/s; k, k_c in N/m; c, c_c in N s/m (PythonFMU 0.7 cannot
write units into modelDescription.xml; the SSP generator adds them on the connectors).

Parameters are tunable with initial="exact", and F_load and E_load are outputs with
initial="exact", so that `fmpy validate` accepts the model description PythonFMU writes.
"""
from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real


class RodLoad(Fmi2Slave):
    author = "servo-fmu contributors"
    description = "Spring-damper load with a press contact on a hydraulic rod (force out; x, v in)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.x = 0.0
        self.v = 0.0
        self.k = 2.0e4
        self.c = 200.0
        self.x0 = 0.0
        self.x_c = 1.0
        self.k_c = 1.0e6
        self.c_c = 2.0e3
        self.E_load = 0.0
        self.F_load = 0.0
        for name, desc in (("x", "rod position [m]"), ("v", "rod velocity [m/s]")):
            self.register_variable(Real(name, causality=Fmi2Causality.input,
                                        variability=Fmi2Variability.continuous,
                                        description=desc))
        self.register_variable(Real("F_load", causality=Fmi2Causality.output,
                                    variability=Fmi2Variability.continuous,
                                    initial=Fmi2Initial.exact,
                                    description="force of the load against the rod [N]",
                                    getter=self.force))
        self.register_variable(Real("E_load", causality=Fmi2Causality.output,
                                    variability=Fmi2Variability.continuous,
                                    initial=Fmi2Initial.exact,
                                    description="work done on the load since t = 0 [J]"))
        for name, desc in (("k", "spring stiffness [N/m]"), ("c", "damping [N s/m]"),
                           ("x0", "spring rest position [m]"),
                           ("x_c", "position where the press contact begins [m]"),
                           ("k_c", "contact stiffness [N/m]"),
                           ("c_c", "contact damping [N s/m]")):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable,
                                        initial=Fmi2Initial.exact, description=desc))

    def force(self):
        f = self.k * (self.x - self.x0) + self.c * self.v
        if self.x > self.x_c:
            f += max(0.0, self.k_c * (self.x - self.x_c) + self.c_c * self.v)
        return f

    def do_step(self, current_time, step_size):
        self.E_load += self.force() * self.v * step_size
        return True
