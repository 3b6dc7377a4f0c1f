<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.spoonful.Console</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Spoonful</name>
  <summary>Caregiver's console for a low-cost feeding robot</summary>
  <description>
    <p>
      Spoonful is a feeding robot built from an Arduino Uno, a six-joint Braccio arm with a spoon,
      an HC-06 Bluetooth module and a ZX distance sensor. A person without hand function orders
      food by voice and eats on their own; the arm holds the spoon level, slows before the mouth
      and waits while the person eats.
    </p>
    <p>This console is where a caregiver sets the robot up:</p>
    <ul>
      <li>connect over Bluetooth or USB, or try everything on the built-in simulated robot</li>
      <li>see the sensor's distance and the joint angles live</li>
      <li>jog the arm and teach the bowls and the mouth, checked before they are saved</li>
      <li>name the foods, set the speeds, and try a whole cycle slowly</li>
    </ul>
    <p>After set-up the robot works on its own, without a computer.</p>
  </description>
  <launchable type="desktop-id">org.spoonful.Console.desktop</launchable>
  <provides>
    <binary>spoonful-console</binary>
    <binary>spoonful-cli</binary>
  </provides>
  <categories>
    <category>Utility</category>
    <category>Accessibility</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
</component>
