from glob import glob

from setuptools import find_packages, setup

package_name = 'servobot_bridge'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml', 'README.md']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.xml')),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        ('share/' + package_name + '/firmware', glob('firmware/*.bs2')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='servobot-pal maintainers',
    maintainer_email='maintainers@servobot-pal.dev',
    description=(
        'Turns gait commands and CGA chromosomes into 12-bit BASIC Stamp activation '
        'frames and sends them over a fault-tolerant serial link.'
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'stamp_bridge = servobot_bridge.bridge_node:main',
            'stamp_emulator = servobot_bridge.emulator:main',
            'stamp_firmware = servobot_bridge.servo_config:main',
            'deploy = servobot_bridge.deploy_node:main',
            'estop = servobot_bridge.estop_node:main',
            'team_goal = servobot_bridge.team_goal_node:main',
        ],
    },
)
