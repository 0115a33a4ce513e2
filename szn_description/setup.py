from glob import glob

from setuptools import find_packages, setup

package_name = 'szn_description'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # for tools outside Python: $(find-pkg-share szn_description)/models/digit_like.xml
        ('share/' + package_name + '/models', glob(package_name + '/models/*.xml')),
        # the robot envelope (what the low level was measured to walk) and the model-error
        # GP of the planner's LIP (npz arrays + its JSON card)
        ('share/' + package_name + '/config', glob('config/*')),
    ],
    # the model also travels inside the Python package, where load_model finds it
    package_data={package_name: ['models/*.xml']},
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='SZN-MPC maintainers',
    maintainer_email='maintainers@szn-mpc.dev',
    description='The Digit-like robot description: MJCF model, joint and site names, '
                'RobotState, the standing pose, the robot envelope and the model-error GP.',
    license='Apache-2.0',
    extras_require={'test': ['pytest']},
)
