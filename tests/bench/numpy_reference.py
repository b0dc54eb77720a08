#!/usr/bin/python3
"""The plain numpy baseline of docs/performance.md: np.loadtxt + lstsq on a CSV recording.

Same model as the C++ estimator (eq. 5 with a bias column), no compensation:
    Y = pulses*Q - d_alpha*sin(theta) - w_ie*sin(L)*sin(theta)*dt
    Y ~ X0*dt*sinc*cos(eta) - X1*dt*sinc*sin(eta) + b*dt,   phi = atan2(X1, X0)
Usage: numpy_reference.py FILE.csv [latitude_deg tilt_deg scale_arcsec_per_pulse]
"""
import sys

import numpy as np

path = sys.argv[1]
lat, tilt, q = (np.radians(float(sys.argv[2])) if len(sys.argv) > 2 else np.radians(30.0),
                np.radians(float(sys.argv[3])) if len(sys.argv) > 3 else np.radians(30.0),
                (float(sys.argv[4]) if len(sys.argv) > 4 else 0.466) * np.pi / 648000.0)
w_ie = 7.2921150e-5
data = np.loadtxt(path, delimiter=",", skiprows=1)
t, a, pulses = data[:, 0], np.radians(data[:, 1]), data[:, 2]
dt = np.diff(t)
da = np.diff(a)
da = (da + np.pi) % (2 * np.pi) - np.pi  # unwrap per step
eta = a[:-1] + da / 2
y = pulses[1:] * q - da * np.sin(tilt) - w_ie * np.sin(lat) * np.sin(tilt) * dt
sinc = np.sinc(da / 2 / np.pi)
h = np.column_stack([dt * sinc * np.cos(eta), -dt * sinc * np.sin(eta), dt])
x, *_ = np.linalg.lstsq(h, y, rcond=None)
phi = np.degrees(np.arctan2(x[1], x[0])) % 360.0
print(f"azimuth {phi:.6f} deg, earth-rate ratio {np.hypot(x[0], x[1]) / (w_ie * np.cos(lat) * np.cos(tilt)):.5f}")
