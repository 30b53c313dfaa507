"""The robot's world model: its pose (a localization filter), the ball (a Kalman filter in
the field frame) and the opponents (tracks from robot detections)."""
