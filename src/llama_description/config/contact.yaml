# Foot-ground contact of the paper's Table I.
stiffness: 1.0e6            # K_ground [N/m]
damping: 1.0e3              # B_ground [N*s/m]
static_friction: 1.0        # F_ST, Coulomb static coefficient [-]
kinetic_friction: 0.7       # F_KE, Coulomb kinetic coefficient [-]
# Stick/slip regularisation (docs/simulator.md): below this tangential speed the
# contact sticks (friction up to static_friction * normal force).
stick_velocity: 0.01        # [m/s]
