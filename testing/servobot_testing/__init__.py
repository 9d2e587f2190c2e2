"""Helpers the whole test suite shares (never shipped): loaded as a pytest plugin by the root
conftest.py, importable from any test as `servobot_testing.<module>`."""
