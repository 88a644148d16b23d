"""State estimation on the controller side: what a robot's sensors report (IMU, joint
encoders, foot contact), turned into the floating base's configuration and velocity.

Nothing here imports MuJoCo: the same estimator runs on a simulated robot's sensor frames
and on a real one's."""
