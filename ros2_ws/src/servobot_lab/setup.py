from glob import glob

from setuptools import find_packages, setup

package_name = 'servobot_lab'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml', 'README.md']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.xml')),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='servobot-pal maintainers',
    maintainer_email='maintainers@servobot-pal.dev',
    description=(
        'The virtual lab: two leg-level ServoBots behind emulated BASIC Stamps, a tracker, a '
        "bumper, and the calibration that measures a robot's gait table."
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'virtual_lab = servobot_lab.virtual_lab:main',
            'calibrate = servobot_lab.calibrate_cli:main',
        ],
    },
)
