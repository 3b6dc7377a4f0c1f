<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>FirmwareBox</name>
    <message>
        <location filename="../app/firmwarebox.cpp" line="29" />
        <location filename="../app/firmwarebox.cpp" line="119" />
        <source>none was built or installed with it</source>
        <translation>no se compiló ni se instaló ninguna con ella</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="105" />
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="106" />
        <source>Uno's &amp;USB port:</source>
        <translation>Puerto &amp;USB del Uno:</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="107" />
        <source>The Uno's USB serial port (usually /dev/ttyACM0), not the Bluetooth link</source>
        <translation>El puerto serie USB del Uno (normalmente /dev/ttyACM0), no el enlace Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="108" />
        <source>The Uno's USB port</source>
        <translation>El puerto USB del Uno</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="109" />
        <source>Before flashing: unplug the HC-06 from D0/D1 (it shares the Uno's serial line and the flash fails while it is there), and connect the Uno with its USB cable. The arm goes limp while the Uno restarts: rest it on the table.</source>
        <translation>Antes de grabar: desconecte el HC-06 de D0/D1 (comparte la línea serie del Uno y la grabación falla mientras está conectado) y conecte el Uno con su cable USB. El brazo queda sin fuerza mientras el Uno se reinicia: apóyelo sobre la mesa.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="112" />
        <source>Flash &amp;now</source>
        <translation>&amp;Grabar ahora</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="113" />
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="115" />
        <source>This console carries firmware %1 (%2 bytes).</source>
        <translation>Esta consola incluye el firmware %1 (%2 bytes).</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="116" />
        <source>of unknown version</source>
        <translation>de versión desconocida</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="119" />
        <source>This console carries no firmware image: %1.</source>
        <translation>Esta consola no incluye ninguna imagen de firmware: %1.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="121" />
        <source>This console carries no firmware image: %1</source>
        <translation>Esta consola no incluye ninguna imagen de firmware: %1</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="134" />
        <source>The robot runs firmware %1, older than the %2 this console carries. Update it: connect the Uno by USB and press "Update the robot's firmware".</source>
        <translation>El robot ejecuta el firmware %1, más antiguo que el %2 que incluye esta consola. Actualícelo: conecte el Uno por USB y pulse "Actualizar el firmware del robot".</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="139" />
        <source>The robot runs firmware %1, the same as this console's.</source>
        <translation>El robot ejecuta el firmware %1, el mismo que el de esta consola.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="142" />
        <source>The robot runs firmware %1, newer than the %2 this console carries: update the console, not the robot.</source>
        <translation>El robot ejecuta el firmware %1, más reciente que el %2 que incluye esta consola: actualice la consola, no el robot.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="146" />
        <source>The robot runs firmware %1.</source>
        <translation>El robot ejecuta el firmware %1.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="147" />
        <source>Connect to the robot to compare its firmware with this console's.</source>
        <translation>Conéctese al robot para comparar su firmware con el de esta consola.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="152" />
        <source>&amp;Update the robot's firmware...</source>
        <translation>&amp;Actualizar el firmware del robot...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="152" />
        <source>&amp;Flash the Uno...</source>
        <translation>&amp;Grabar el firmware en el Uno...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="177" />
        <source>Waiting for the Uno's bootloader...</source>
        <translation>Esperando al cargador de arranque (bootloader) del Uno...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="186" />
        <source>Writing the firmware... %1%</source>
        <translation>Escribiendo el firmware... %1%</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="188" />
        <source>Verifying... %1%</source>
        <translation>Verificando... %1%</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="196" />
        <source>Firmware %1 written and verified. Plug the HC-06 back in and connect to the robot.</source>
        <translation>Firmware %1 escrito y verificado. Vuelva a conectar el HC-06 y conéctese al robot.</translation>
    </message>
</context>
<context>
    <name>FirmwareImage</name>
    <message>
        <location filename="../core/firmwareimage.cpp" line="57" />
        <source>no firmware image was named</source>
        <translation>no se indicó ninguna imagen de firmware</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="62" />
        <source>cannot read %1: %2</source>
        <translation>no se puede leer %1: %2</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="86" />
        <source>%1, line %2: not an Intel HEX record</source>
        <translation>%1, línea %2: no es un registro Intel HEX</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="94" />
        <source>%1 is larger than the Uno's 32,256 bytes of flash</source>
        <translation>%1 es mayor que los 32.256 bytes de memoria flash del Uno</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="107" />
        <source>%1 holds no complete image</source>
        <translation>%1 no contiene ninguna imagen completa</translation>
    </message>
</context>
<context>
    <name>RobotState</name>
    <message>
        <location filename="../app/robotstate.cpp" line="48" />
        <source>No robot</source>
        <translation>Sin robot</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="49" />
        <location filename="../app/robotstate.cpp" line="90" />
        <source>Ready</source>
        <translation>Listo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="50" />
        <source>Moving</source>
        <translation>En movimiento</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="51" />
        <location filename="../app/robotstate.cpp" line="242" />
        <source>At the mouth</source>
        <translation>En la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="52" />
        <source>Held</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="53" />
        <source>Fault</source>
        <translation>Fallo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="87" />
        <source>Starting up: rising slowly to rest</source>
        <translation>Arrancando: sube despacio a reposo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="92" />
        <source>Ready, at rest</source>
        <translation>Listo, en reposo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="94" />
        <source>Ready, away from rest: an order starts from here; Home takes it to rest</source>
        <translation>Listo, fuera de reposo: una orden empieza desde aquí; la orden Home lo lleva a reposo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="96" />
        <source>Jogging</source>
        <translation>Movimiento manual</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="97" />
        <source>Moving to a pose</source>
        <translation>Yendo a una postura</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="99" />
        <source>Scooping food</source>
        <translation>Tomando comida</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="99" />
        <source>Scooping %1</source>
        <translation>Tomando %1</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="102" />
        <source>Carrying to the mouth</source>
        <translation>Llevando a la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="102" />
        <source>Carrying %1 to the mouth</source>
        <translation>Llevando %1 a la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="104" />
        <source>Approaching the mouth slowly</source>
        <translation>Acercándose despacio a la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="105" />
        <source>At the mouth, waiting for the person</source>
        <translation>En la boca, esperando a la persona</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="106" />
        <source>Eating: waiting until the person draws back</source>
        <translation>Comiendo: espera a que la persona se retire</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="107" />
        <source>Returning to rest</source>
        <translation>Volviendo a reposo</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="109" />
        <source>Held where it stopped. Resume continues, any other command starts afresh.</source>
        <translation>Detenido donde se paró. Reanudar continúa; cualquier otra orden empieza de nuevo.</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="113" />
        <source>Unknown state</source>
        <translation>Estado desconocido</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="115" />
        <source>Fault: the distance sensor does not answer, so the arm will not go to the mouth</source>
        <translation>Fallo: el sensor de distancia no responde, así que el brazo no irá a la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="117" />
        <source>It uses the factory poses: nothing of its own is kept on it yet (a new robot), or its memory was damaged</source>
        <translation>Usa las poses de fábrica: aún no tiene nada propio guardado (un robot nuevo), o su memoria se dañó</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="172" />
        <source>Robot state: %1</source>
        <translation>Estado del robot: %1</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="194" />
        <source>Time to the mouth</source>
        <translation>Tiempo hasta la boca</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="241" />
        <source>Scoop</source>
        <translation>Recoger</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="241" />
        <source>Carry</source>
        <translation>Llevar</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="242" />
        <source>Approach</source>
        <translation>Acercarse</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="243" />
        <source>Eat</source>
        <translation>Comer</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="243" />
        <source>Return</source>
        <translation>Volver</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="264" />
        <source>%1 (in progress)</source>
        <translation>%1 (en curso)</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="271" />
        <source>At the mouth in about %1 s</source>
        <translation>En la boca en unos %1 s</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="273" />
        <source>No spoonful under way</source>
        <translation>Ninguna cucharada en curso</translation>
    </message>
</context>
<context>
    <name>spoonful</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="57" />
        <source>No microphone: the system lists no audio input device. Plug one in, and check that the sound server runs (PulseAudio, or PipeWire with pipewire-pulse) and that the input is not muted.</source>
        <translation>No hay micrófono: el sistema no muestra ningún dispositivo de entrada de audio. Conecte uno y compruebe que el servidor de sonido está en marcha (PulseAudio, o PipeWire con pipewire-pulse) y que la entrada no está silenciada.</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="141" />
        <source>This console was built without Qt Multimedia, so it cannot use a microphone: install qt6-multimedia-dev and build it again.</source>
        <translation>Esta consola se compiló sin Qt Multimedia, así que no puede usar un micrófono: instale qt6-multimedia-dev y vuelva a compilarla.</translation>
    </message>
</context>
<context>
    <name>spoonful::ArmGeometry</name>
    <message>
        <location filename="../core/armgeometry.cpp" line="27" />
        <source>base</source>
        <translation>base</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="28" />
        <source>shoulder</source>
        <translation>hombro</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="29" />
        <source>elbow</source>
        <translation>codo</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="30" />
        <source>wrist pitch</source>
        <translation>inclinación de muñeca</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="31" />
        <source>wrist roll</source>
        <translation>giro de muñeca</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="32" />
        <source>gripper</source>
        <translation>pinza</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="43" />
        <source>(%1, %2, %3)%4</source>
        <translation>(%1, %2, %3)%4</translation>
    </message>
</context>
<context>
    <name>spoonful::BluetoothLink</name>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="96" />
        <source>No Bluetooth address given: choose the robot's module (an HC-06) from the paired devices.</source>
        <translation>No se ha indicado ninguna dirección Bluetooth: elija el módulo del robot (un HC-06) entre los dispositivos emparejados.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="101" />
        <source>This computer has no Bluetooth adapter (or it is switched off). Plug in a Bluetooth adapter or switch Bluetooth on, then try again; a USB cable to the robot works too.</source>
        <translation>Este ordenador no tiene adaptador Bluetooth (o está apagado). Conecte un adaptador Bluetooth o active el Bluetooth y vuelva a intentarlo; un cable USB al robot también sirve.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="106" />
        <source>Bluetooth is switched off on this computer. Switch it on (in the system settings, or: bluetoothctl power on), then try again.</source>
        <translation>El Bluetooth está desactivado en este ordenador. Actívelo (en los ajustes del sistema, o con: bluetoothctl power on) y vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="113" />
        <source>Pair the HC-06 first (PIN 1234 by default): in the system's Bluetooth settings, or with bluetoothctl: scan on, pair %1, trust %1. Then try again.</source>
        <translation>Empareje primero el HC-06 (PIN 1234 de fábrica): en los ajustes Bluetooth del sistema, o con bluetoothctl: scan on, pair %1, trust %1. Después vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="168" />
        <source>The Bluetooth link to %1 was lost: out of range, switched off, or the robot was reset.</source>
        <translation>Se perdió el enlace Bluetooth con %1: fuera de alcance, apagado, o el robot se reinició.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="171" />
        <source>%1 closed the connection at once: is a phone connected to it? (The HC-06 takes one connection at a time.)</source>
        <translation>%1 cerró la conexión enseguida: ¿hay un teléfono conectado a él? (El HC-06 solo admite una conexión a la vez.)</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="193" />
        <source>The Bluetooth link to %1 was lost (%2): out of range, switched off, or the robot was reset.</source>
        <translation>Se perdió el enlace Bluetooth con %1 (%2): fuera de alcance, apagado, o el robot se reinició.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="199" />
        <source>%1 Channel %2, where the HC-06 serves, did not answer either (%3).</source>
        <translation>%1 El canal %2, en el que responde el HC-06, tampoco contestó (%3).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="213" />
        <source>Bluetooth refused the connection to %1 (%2). If your user may not use Bluetooth, add yourself to the bluetooth group: sudo usermod -aG bluetooth $USER, then log in again. If the HC-06 refused the PIN, remove it from the paired devices and pair again (PIN 1234 by default).</source>
        <translation>El Bluetooth rechazó la conexión con %1 (%2). Si su usuario no puede usar el Bluetooth, añádase al grupo bluetooth: sudo usermod -aG bluetooth $USER, y vuelva a iniciar sesión. Si el HC-06 rechazó el PIN, quítelo de los dispositivos emparejados y empareje de nuevo (PIN 1234 de fábrica).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="220" />
        <source>%1 refused the pairing (%2): remove it from the paired devices and pair again with its PIN (1234 by default).</source>
        <translation>%1 rechazó el emparejamiento (%2): quítelo de los dispositivos emparejados y empareje de nuevo con su PIN (1234 de fábrica).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="225" />
        <source>No answer from %1: is the robot switched on, within about 10 m, and not connected to a phone? (The HC-06 takes one connection at a time.)</source>
        <translation>%1 no responde: ¿está el robot encendido, a menos de unos 10 m y sin ningún teléfono conectado? (El HC-06 solo admite una conexión a la vez.)</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="230" />
        <source>%1 offers no serial port service: is it the robot's Bluetooth module (an HC-06)? Switch the robot off and on and try again.</source>
        <translation>%1 no ofrece ningún servicio de puerto serie: ¿es el módulo Bluetooth del robot (un HC-06)? Apague y encienda el robot y vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="235" />
        <source>BlueZ says %1 is not available (%2): switch the robot off and on, make sure no phone is connected to it, and try again.</source>
        <translation>BlueZ indica que %1 no está disponible (%2): apague y encienda el robot, compruebe que no hay ningún teléfono conectado a él y vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="238" />
        <source>Could not connect to %1: %2.</source>
        <translation>No se pudo conectar con %1: %2.</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/bluetoothlink.cpp" line="265" />
        <source>%1 offers no serial port service (service discovery found %n service(s), none a serial port): is it the robot's Bluetooth module (an HC-06)?</source>
        <translation>
            <numerusform>%1 no ofrece ningún servicio de puerto serie (la búsqueda de servicios encontró %n servicio, que no es un puerto serie): ¿es el módulo Bluetooth del robot (un HC-06)?</numerusform>
            <numerusform>%1 no ofrece ningún servicio de puerto serie (la búsqueda de servicios encontró %n servicios, ninguno un puerto serie): ¿es el módulo Bluetooth del robot (un HC-06)?</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="277" />
        <source>Could not find the serial port service of %1 (%2): is the robot switched on and within range?</source>
        <translation>No se encontró el servicio de puerto serie de %1 (%2): ¿está el robot encendido y al alcance?</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="297" />
        <source>No answer from %1 within %2 s: is the robot switched on, within about 10 m, and not connected to a phone?</source>
        <translation>%1 no responde en %2 s: ¿está el robot encendido, a menos de unos 10 m y sin ningún teléfono conectado?</translation>
    </message>
</context>
<context>
    <name>spoonful::BluezPairing</name>
    <message>
        <location filename="../core/bluezpairing.cpp" line="160" />
        <source>The system's message bus (D-Bus) is not reachable, so Bluetooth cannot be used: log in to a desktop session, or start dbus.</source>
        <translation>No se puede acceder al bus de mensajes del sistema (D-Bus), así que no se puede usar el Bluetooth: inicie una sesión de escritorio o arranque dbus.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="201" />
        <source>This computer has no Bluetooth adapter that BlueZ can use: plug one in, or unblock it with 'rfkill unblock bluetooth'.</source>
        <translation>Este ordenador no tiene ningún adaptador Bluetooth que BlueZ pueda usar: conecte uno o desbloquéelo con 'rfkill unblock bluetooth'.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="211" />
        <location filename="../core/bluezpairing.cpp" line="227" />
        <location filename="../core/bluezpairing.cpp" line="315" />
        <source>Bluetooth is switched off: turn it on in the system's settings (or 'bluetoothctl power on'), then pair again.</source>
        <translation>El Bluetooth está desactivado: actívelo en los ajustes del sistema (o con 'bluetoothctl power on') y vuelva a emparejar.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="224" />
        <source>The robot %1 is not in range, or has not been found yet: switch it on (the module's light blinks), bring it within a few metres and search again.</source>
        <translation>El robot %1 no está al alcance o aún no se ha encontrado: enciéndalo (la luz del módulo parpadea), acérquelo a unos pocos metros y busque de nuevo.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="237" />
        <source>The console could not offer its pairing agent on D-Bus (%1).</source>
        <translation>La consola no pudo ofrecer su agente de emparejamiento en D-Bus (%1).</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="261" />
        <source>Paired with the robot %1.</source>
        <translation>Emparejado con el robot %1.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="301" />
        <source>The robot refused the PIN %1. The HC-06's factory PIN is 1234; if it was changed at set-up, type that one.</source>
        <translation>El robot rechazó el PIN %1. El PIN de fábrica del HC-06 es 1234; si se cambió durante la configuración, escriba ese.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="304" />
        <source>Pairing was cancelled before the robot answered: try again.</source>
        <translation>El emparejamiento se canceló antes de que el robot respondiera: vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="309" />
        <source>The robot did not answer: check that it is switched on (the module's light blinks) and within a few metres, then pair again.</source>
        <translation>El robot no respondió: compruebe que está encendido (la luz del módulo parpadea) y a pocos metros, y vuelva a emparejar.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="312" />
        <source>Another pairing with the robot is under way (perhaps in the system's Bluetooth settings): finish or cancel it, then pair again.</source>
        <translation>Ya hay otro emparejamiento con el robot en curso (quizá en los ajustes Bluetooth del sistema): termínelo o cancélelo y vuelva a emparejar.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="319" />
        <source>The Bluetooth service (BlueZ) is not running: install the 'bluez' package and start it with 'sudo systemctl start bluetooth'.</source>
        <translation>El servicio Bluetooth (BlueZ) no está en marcha: instale el paquete 'bluez' y arránquelo con 'sudo systemctl start bluetooth'.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="322" />
        <source>This user may not pair Bluetooth devices: log in at the computer's own screen, or ask the administrator to allow it.</source>
        <translation>Este usuario no puede emparejar dispositivos Bluetooth: inicie sesión en la pantalla del propio ordenador o pida al administrador que lo permita.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="324" />
        <source>Pairing failed: %1 (%2).</source>
        <translation>El emparejamiento ha fallado: %1 (%2).</translation>
    </message>
</context>
<context>
    <name>spoonful::ConsoleModel</name>
    <message>
        <location filename="../core/consolelibrary.cpp" line="63" />
        <source>My robot</source>
        <translation>Mi robot</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="76" />
        <source>not created: no robot is connected to take the values from</source>
        <translation>no se creó: no hay ningún robot conectado del que tomar los valores</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="83" />
        <source>not created: no profile is open to copy</source>
        <translation>no se creó: no hay ningún perfil abierto que copiar</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="98" />
        <source>not created: a profile needs a name</source>
        <translation>no se creó: un perfil necesita un nombre</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="126" />
        <location filename="../core/consolelibrary.cpp" line="145" />
        <location filename="../core/consolelibrary.cpp" line="161" />
        <location filename="../core/consolelibrary.cpp" line="177" />
        <location filename="../core/consolelibrary.cpp" line="196" />
        <location filename="../core/consolelibrary.cpp" line="224" />
        <location filename="../core/consolelibrary.cpp" line="233" />
        <location filename="../core/consolemodel.cpp" line="67" />
        <source>no profile is open</source>
        <translation>no hay ningún perfil abierto</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="128" />
        <source>a profile needs a name</source>
        <translation>un perfil necesita un nombre</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="147" />
        <source>not a numeric setting</source>
        <translation>no es un ajuste numérico</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="163" />
        <location filename="../core/consolemodel.cpp" line="159" />
        <source>there is no such bowl</source>
        <translation>no existe ese cuenco</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="166" />
        <location filename="../core/consolelibrary.cpp" line="184" />
        <location filename="../core/consolemodel.cpp" line="186" />
        <source>Food %1: %2</source>
        <translation>Comida %1: %2</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="198" />
        <location filename="../core/consolemodel.cpp" line="105" />
        <source>there is no such pose slot</source>
        <translation>no existe esa pose</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="231" />
        <location filename="../core/consolemodel.cpp" line="65" />
        <location filename="../core/consolemodel.cpp" line="103" />
        <location filename="../core/consolemodel.cpp" line="164" />
        <location filename="../core/consolemodel.cpp" line="179" />
        <source>no robot is connected</source>
        <translation>no hay ningún robot conectado</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="69" />
        <source>an upload is already under way</source>
        <translation>ya hay un envío en curso</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="108" />
        <source>the arm is still moving: wait until it holds still</source>
        <translation>el brazo aún se mueve: espere a que esté quieto</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="122" />
        <location filename="../core/consolemodel.cpp" line="204" />
        <location filename="../core/consolemodel.cpp" line="220" />
        <source>the connection is gone</source>
        <translation>se ha perdido la conexión</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="125" />
        <source>the robot refused: %1</source>
        <translation>el robot lo rechazó: %1</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="132" />
        <source>%1 (the pose was put back)</source>
        <translation>%1 (se restauró la pose anterior)</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="145" />
        <source>taught, but the profile was not saved: %1</source>
        <translation>pose enseñada, pero el perfil no se guardó: %1</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="227" />
        <source>Food %1: the robot refused a stand-in name on the way to the new names: %2</source>
        <translation>Comida %1: el robot rechazó un nombre provisional camino de los nombres nuevos: %2</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="229" />
        <source>Food %1: the robot refused: %2</source>
        <translation>Comida %1: el robot lo rechazó: %2</translation>
    </message>
</context>
<context>
    <name>spoonful::FirmwareFlasher</name>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="122" />
        <source>avrdude said nothing for %1 s, so it was stopped: the Uno stopped answering on %2 (unplugged?). Plug it in again and flash once more.</source>
        <translation>avrdude no dijo nada durante %1 s, así que se detuvo: el Uno dejó de responder en %2 (¿desenchufado?). Vuelva a conectarlo y grabe otra vez.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="127" />
        <source>Flashing was cancelled. The Uno may hold a partly written image: flash it again before using the robot.</source>
        <translation>Se canceló la grabación. Puede que el Uno tenga una imagen escrita a medias: vuelva a grabarlo antes de usar el robot.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="178" />
        <source>The console has no firmware image to flash (%1). Build it with firmware/avr/build.sh or install the console with its firmware.</source>
        <translation>La consola no tiene ninguna imagen de firmware que grabar (%1). Compílela con firmware/avr/build.sh o instale la consola con su firmware.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="180" />
        <source>none found</source>
        <translation>no se encontró ninguna</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="182" />
        <source>avrdude is not installed (or "%1" cannot be run). Install it with: sudo apt-get install avrdude</source>
        <translation>avrdude no está instalado (o no se puede ejecutar "%1"). Instálelo con: sudo apt-get install avrdude</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="185" />
        <source>There is no serial port %1. Plug the Uno in with its USB cable and choose its port (usually /dev/ttyACM0).</source>
        <translation>No existe el puerto serie %1. Conecte el Uno con su cable USB y elija su puerto (normalmente /dev/ttyACM0).</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="188" />
        <source>%1 is in use by another program (a serial monitor, the Arduino IDE, ModemManager). Close it and flash again.</source>
        <translation>%1 está en uso por otro programa (un monitor serie, el IDE de Arduino, ModemManager). Ciérrelo y vuelva a grabar.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="191" />
        <source>No permission to open %1. Add yourself to the dialout group: sudo usermod -aG dialout $USER, then log out and in again.</source>
        <translation>No tiene permiso para abrir %1. Añádase al grupo dialout: sudo usermod -aG dialout $USER, y cierre la sesión y vuelva a iniciarla.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="194" />
        <source>The Uno's bootloader did not answer on %1. Flash over the USB cable, not the Bluetooth link; unplug the HC-06 from D0/D1 (it shares the serial line); if it still fails, press the Uno's reset button just as flashing starts.</source>
        <translation>El cargador de arranque del Uno no respondió en %1. Grabe por el cable USB, no por el enlace Bluetooth; desconecte el HC-06 de D0/D1 (comparte la línea serie); si sigue fallando, pulse el botón de reinicio del Uno justo cuando empiece la grabación.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="201" />
        <source>The flash did not verify: what was read back differs from the image%1. Flash again; if it keeps failing at the same place, the Uno's flash may be worn out.</source>
        <translation>La grabación no superó la verificación: lo que se leyó difiere de la imagen%1. Vuelva a grabar; si sigue fallando en el mismo sitio, puede que la memoria flash del Uno esté desgastada.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="203" />
        <source> (first at byte %1)</source>
        <translation> (la primera diferencia, en el byte %1)</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="216" />
        <source>avrdude failed (exit code %1): %2</source>
        <translation>avrdude falló (código de salida %1): %2</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="216" />
        <source>no output</source>
        <translation>sin salida</translation>
    </message>
</context>
<context>
    <name>spoonful::FoodNames</name>
    <message>
        <location filename="../core/foodnames.cpp" line="60" />
        <source>Every bowl needs a name: the person orders food by its name</source>
        <translation>Cada cuenco necesita un nombre: la persona pide la comida por su nombre</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="63" />
        <source>A food name has at most %1 characters</source>
        <translation>Un nombre de comida tiene como mucho %1 caracteres</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="66" />
        <source>A food name holds only letters (accented ones too), spaces and hyphens, with no space at either end</source>
        <translation>Un nombre de comida solo lleva letras (también acentuadas), espacios y guiones, sin espacio al principio ni al final</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="70" />
        <source>A food name needs at least one letter</source>
        <translation>Un nombre de comida necesita al menos una letra</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="72" />
        <source>"%1" is heard as a command (stop or resume): a bowl with it in its name could stop the arm or be served by a resume</source>
        <translation>«%1» se oye como una orden (parar o reanudar): un cuenco con esa palabra en su nombre podría parar el brazo o servirse con un «reanudar»</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="77" />
        <source>"%1" is heard as a negation ("no", "sin", "sans" ...): the robot never serves a phrase with it, so nobody could order this bowl</source>
        <translation>«%1» se oye como una negación («no», «sin», «sans» ...): el robot nunca sirve una frase que la contenga, así que nadie podría pedir este cuenco</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="82" />
        <source>Bowl %1 has this name already: the person could not say which bowl they want</source>
        <translation>El cuenco %1 ya tiene este nombre: la persona no podría decir qué cuenco quiere</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="120" />
        <source>"%1" cannot be in a food name (letters, accented ones too, spaces and hyphens only)</source>
        <translation>«%1» no puede ir en un nombre de comida (solo letras, también acentuadas, espacios y guiones)</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="136" />
        <source>A food name cannot start with a space</source>
        <translation>Un nombre de comida no puede empezar por un espacio</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="143" />
        <source>A food name cannot end with a space</source>
        <translation>Un nombre de comida no puede terminar en un espacio</translation>
    </message>
</context>
<context>
    <name>spoonful::Hc06Setup</name>
    <message>
        <location filename="../core/hc06setup.cpp" line="193" />
        <source>The module answers at %1 baud (%2 commands).</source>
        <translation>El módulo responde a %1 baudios (órdenes %2).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="195" />
        <source>original</source>
        <translation>originales</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="195" />
        <source>CR LF</source>
        <translation>CR LF</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="200" />
        <source>The module did not answer at any baud rate. Check that it is not connected over Bluetooth (its light must blink, not glow), that its TX goes to the adapter's RX and its RX to the adapter's TX, and that it has power (docs/hc06.md).</source>
        <translation>El módulo no respondió a ninguna velocidad. Compruebe que no está conectado por Bluetooth (su luz debe parpadear, no quedarse fija), que su TX va al RX del adaptador y su RX al TX del adaptador, y que tiene alimentación (docs/hc06.md).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="224" />
        <source>The module did not say its version.</source>
        <translation>El módulo no indicó su versión.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="228" />
        <source>Module firmware: %1.</source>
        <translation>Firmware del módulo: %1.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="243" />
        <source>The module is now called "%1"; phones see the new name after searching again.</source>
        <translation>El módulo se llama ahora «%1»; los teléfonos verán el nuevo nombre cuando vuelvan a buscar.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="245" />
        <source>The module did not take the name (it answered "%1").</source>
        <translation>El módulo no aceptó el nombre (respondió «%1»).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="261" />
        <source>The PIN is changed. Pair again with the new PIN: computers and phones paired before must forget the robot first.</source>
        <translation>El PIN se ha cambiado. Vuelva a emparejar con el nuevo PIN: los ordenadores y teléfonos emparejados antes deben olvidar primero el robot.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="263" />
        <source>The module did not take the PIN (it answered "%1").</source>
        <translation>El módulo no aceptó el PIN (respondió «%1»).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="280" />
        <source>The module did not take %1 baud (it answered "%2").</source>
        <translation>El módulo no aceptó %1 baudios (respondió «%2»).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="292" />
        <source>The module took %1 baud but does not answer at it: detect it again.</source>
        <translation>El módulo aceptó %1 baudios pero no responde a esa velocidad: vuelva a detectarlo.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="297" />
        <source>The module now talks at %1 baud. The robot's firmware must use the same rate (SPOONFUL_BAUD, 9600 unless it was built otherwise).</source>
        <translation>El módulo habla ahora a %1 baudios. El firmware del robot debe usar la misma velocidad (SPOONFUL_BAUD, 9600 salvo que se haya compilado de otro modo).</translation>
    </message>
</context>
<context>
    <name>spoonful::Jog</name>
    <message>
        <location filename="../core/armjog.cpp" line="20" />
        <source>the calibration is not valid (each direction must be +1 or -1, each offset within -180 to 180 degrees)</source>
        <translation>la calibración no es válida (cada sentido debe ser +1 o -1 y cada desfase debe estar entre -180 y 180 grados)</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="26" />
        <source>the jog step is not a number</source>
        <translation>el paso del movimiento manual no es un número</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="38" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: that is out of the arm's reach</source>
        <translation>la punta de la cuchara no puede ir a %1 con la cuchara inclinada %2: está fuera del alcance del brazo</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="43" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: the %3 would be outside its limits</source>
        <translation>la punta de la cuchara no puede ir a %1 con la cuchara inclinada %2: el servo de %3 quedaría fuera de sus límites</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="48" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: no pose within the joint limits gets there</source>
        <translation>la punta de la cuchara no puede ir a %1 con la cuchara inclinada %2: ninguna pose dentro de los límites de las articulaciones llega allí</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="78" />
        <source>the spoon tip strays %1%2 from the straight line</source>
        <translation>la punta de la cuchara se aparta %1%2 de la línea recta</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="81" />
        <source>the wrist or elbow moves %1%3 for a %2%3 step</source>
        <translation>la muñeca o el codo se mueven %1%3 para un paso de %2%3</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="84" />
        <source>the arm would have to swing to get there (%1): jog in smaller steps</source>
        <translation>el brazo tendría que dar un giro amplio para llegar allí (%1): muévalo en pasos más pequeños</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="93" />
        <source>at %1 of the jog %2</source>
        <translation>al %1 del movimiento, %2</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="114" />
        <location filename="../core/armjog.cpp" line="136" />
        <source>the jog step or the calibration is not valid</source>
        <translation>el paso del movimiento manual o la calibración no son válidos</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="122" />
        <source>the spoon tip is straight above or below the mouth pose's tip: there is no horizontal direction towards the mouth</source>
        <translation>la punta de la cuchara está justo encima o debajo de la punta de la pose de la boca: no hay ninguna dirección horizontal hacia la boca</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="149" />
        <source>there is no horizontal direction to move sideways to</source>
        <translation>no hay ninguna dirección horizontal hacia la que moverse de lado</translation>
    </message>
</context>
<context>
    <name>spoonful::LinkConfig</name>
    <message>
        <location filename="../core/linkconfig.cpp" line="54" />
        <source>The simulated robot's speed must be above 0 and at most %1 (1 is real time), not %2.</source>
        <translation>La velocidad del robot simulado debe ser mayor que 0 y como mucho %1 (1 es tiempo real), no %2.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="62" />
        <source>No serial port given: choose the robot's port (such as /dev/ttyACM0 or /dev/rfcomm0).</source>
        <translation>No se ha indicado ningún puerto serie: elija el puerto del robot (como /dev/ttyACM0 o /dev/rfcomm0).</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="66" />
        <source>%1 is not a baud rate for the serial port: the robot speaks at 9600.</source>
        <translation>%1 no es una velocidad en baudios válida para el puerto serie: el robot habla a 9600.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="73" />
        <source>"%1" is not a Bluetooth address: it is written like 98:D3:31:FB:12:34.</source>
        <translation>«%1» no es una dirección Bluetooth: se escribe así: 98:D3:31:FB:12:34.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="79" />
        <source>Unknown kind of link.</source>
        <translation>Tipo de enlace desconocido.</translation>
    </message>
</context>
<context>
    <name>spoonful::MicrophoneInput</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="101" />
        <source>The microphone "%1" did not start (error %2).</source>
        <translation>El micrófono «%1» no se puso en marcha (error %2).</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="114" />
        <source>The microphone stopped (error %1).</source>
        <translation>El micrófono se detuvo (error %1).</translation>
    </message>
</context>
<context>
    <name>spoonful::PathCheck</name>
    <message>
        <location filename="../core/pathcheck.cpp" line="42" />
        <source>the elbow</source>
        <translation>el codo</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="43" />
        <source>the wrist</source>
        <translation>la muñeca</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="44" />
        <source>the spoon tip</source>
        <translation>la punta de la cuchara</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="87" />
        <source>the %1 servo is at %2, outside its limits %3-%4</source>
        <translation>el servo de %1 está en %2, fuera de sus límites %3-%4</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="94" />
        <source>%1 is %2%3 below the table</source>
        <translation>%1 está %2%3 por debajo de la mesa</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="99" />
        <source>the spoon tilts %1 from level while carrying food (tolerance %2)</source>
        <translation>la cuchara se inclina %1 respecto a la horizontal al llevar comida (tolerancia %2)</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="126" />
        <source>the calibration is not valid</source>
        <translation>la calibración no es válida</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="133" />
        <source>the table height or the pitch tolerance is not valid</source>
        <translation>la altura de la mesa o la tolerancia de inclinación no son válidas</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="138" />
        <source>there are no poses to check</source>
        <translation>no hay poses que comprobar</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="142" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="156" />
        <source>segment %1 (%2 -&gt; %3) at %4: %5</source>
        <translation>tramo %1 (%2 -&gt; %3) al %4: %5</translation>
    </message>
</context>
<context>
    <name>spoonful::Profile</name>
    <message>
        <location filename="../core/profile.cpp" line="39" />
        <location filename="../core/profile.cpp" line="228" />
        <location filename="../core/profilereader.cpp" line="216" />
        <source>setting %1</source>
        <translation>ajuste %1</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="43" />
        <source>%1: %2 is not %3</source>
        <translation>%1: %2 no es %3</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="47" />
        <source>%1: %2 is outside %3 to %4</source>
        <translation>%1: %2 está fuera del intervalo de %3 a %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="31" />
        <source> or </source>
        <comment>between the values a setting allows: 1 or -1</comment>
        <translation> o </translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="158" />
        <location filename="../core/profile.cpp" line="223" />
        <location filename="../core/profilereader.cpp" line="138" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="162" />
        <source>%1: joint %2 is %3, beyond %4</source>
        <translation>%1: la articulación %2 está en %3, por encima de %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="168" />
        <source>%1: joint %2 is %3, below %4</source>
        <translation>%1: la articulación %2 está en %3, por debajo de %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="175" />
        <source>%1: refused by the firmware's pose check</source>
        <translation>%1: rechazada por la comprobación de poses del firmware</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="184" />
        <source>food %1: "%2" is not a food name (up to %3 of a-z, space and -, no space at either end)</source>
        <translation>comida %1: «%2» no es un nombre de comida (hasta %3 caracteres entre a-z, espacio y -, sin espacio al principio ni al final)</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="196" />
        <source>food %1: "%2": %3</source>
        <translation>comida %1: «%2»: %3</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="213" />
        <source>(no name)</source>
        <translation>(sin nombre)</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="236" />
        <source>food %1</source>
        <translation>comida %1</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="56" />
        <source>not valid JSON at line %1, column %2 (byte %3): %4</source>
        <translation>JSON no válido en la línea %1, columna %2 (byte %3): %4</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="98" />
        <source>empty file</source>
        <translation>archivo vacío</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="102" />
        <source>%1 bytes, too large to be a profile (at most %2)</source>
        <translation>%1 bytes, demasiado grande para ser un perfil (como mucho %2)</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="116" />
        <source>expected a JSON object at the top, found a list</source>
        <translation>se esperaba un objeto JSON en el nivel superior y se encontró una lista</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="125" />
        <source>schema: missing (a profile says which schema it follows)</source>
        <translation>esquema (schema): falta (un perfil indica qué esquema sigue)</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="133" />
        <source>schema %1 is newer than this console reads (up to %2): open it with a newer Spoonful</source>
        <translation>el esquema %1 es más nuevo de lo que esta consola puede leer (hasta %2): ábralo con una versión más reciente de Spoonful</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="142" />
        <source>schema %1 is no profile schema</source>
        <translation>el esquema %1 no es un esquema de perfil</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="27" />
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="28" />
        <source>true/false</source>
        <translation>true/false</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="29" />
        <source>a number</source>
        <translation>un número</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="30" />
        <source>a string</source>
        <translation>un texto</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="31" />
        <source>a list</source>
        <translation>una lista</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="32" />
        <source>an object</source>
        <translation>un objeto</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="33" />
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="46" />
        <source>%1unknown key "%2" (it would be lost on saving)</source>
        <translation>%1clave desconocida «%2» (se perdería al guardar)</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="59" />
        <location filename="../core/profilereader.cpp" line="141" />
        <source>%1: missing</source>
        <translation>%1: falta</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="63" />
        <source>%1: expected text, found %2</source>
        <translation>%1: se esperaba texto, se encontró %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="75" />
        <location filename="../core/profilereader.cpp" line="82" />
        <source>%1: expected a whole number, found %2</source>
        <translation>%1: se esperaba un número entero, se encontró %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="95" />
        <source>%1: expected a number, found %2</source>
        <translation>%1: se esperaba un número, se encontró %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="102" />
        <source>%1: %2 is no angle</source>
        <translation>%1: %2 no es un ángulo</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="109" />
        <source>%1: %2 has more decimals than the format allows (%3)</source>
        <translation>%1: %2 tiene más decimales de los que permite el formato (%3)</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="113" />
        <source>whole degrees</source>
        <translation>grados enteros</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="114" />
        <source>one decimal</source>
        <translation>un decimal</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="124" />
        <source>poses: %1</source>
        <translation>poses: %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="126" />
        <location filename="../core/profilereader.cpp" line="174" />
        <location filename="../core/profilereader.cpp" line="234" />
        <source>missing</source>
        <translation>falta</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="127" />
        <location filename="../core/profilereader.cpp" line="235" />
        <source>expected an object, found %1</source>
        <translation>se esperaba un objeto, se encontró %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="147" />
        <source>%1: expected a list of %2 angles, found %3</source>
        <translation>%1: se esperaba una lista de %2 ángulos, se encontró %3</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="151" />
        <source>%1 values</source>
        <translation>%1 valores</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="159" />
        <source>%1: joint %2</source>
        <translation>%1: articulación %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="171" />
        <source>foods: %1</source>
        <translation>comidas (foods): %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="176" />
        <source>expected %1 names, found %2</source>
        <translation>se esperaban %1 nombres, se encontraron %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="180" />
        <source>expected a list of names, found %1</source>
        <translation>se esperaba una lista de nombres, se encontró %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="187" />
        <source>food %1: expected text, found %2</source>
        <translation>comida %1: se esperaba texto, se encontró %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="211" />
        <source>setting %1: missing</source>
        <translation>ajuste %1: falta</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="232" />
        <source>settings: %1</source>
        <translation>ajustes (settings): %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ProfileStore</name>
    <message>
        <location filename="../core/profilestore.cpp" line="111" />
        <source>not a regular file</source>
        <translation>no es un archivo normal</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="115" />
        <source>%1 bytes, too large to be a profile (at most %2)</source>
        <translation>%1 bytes, demasiado grande para ser un perfil (como mucho %2)</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="121" />
        <source>cannot be read: %1</source>
        <translation>no se puede leer: %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="136" />
        <source>%1 is not a directory</source>
        <translation>%1 no es una carpeta</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="147" />
        <source>not a profile file name (a-z, 0-9 and - before .json)</source>
        <translation>no es un nombre de archivo de perfil (a-z, 0-9 y - antes de .json)</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="171" />
        <location filename="../core/profilestore.cpp" line="268" />
        <source>"%1" is not a profile id</source>
        <translation>«%1» no es un identificador de perfil</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="178" />
        <source>%1: no such profile in %2</source>
        <translation>%1: no existe ese perfil en %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="195" />
        <source>not saved: %1</source>
        <translation>no se guardó: %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="199" />
        <source>not saved: "%1" is not a profile id</source>
        <translation>no se guardó: «%1» no es un identificador de perfil</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="210" />
        <source>not saved: cannot create the directory %1</source>
        <translation>no se guardó: no se puede crear la carpeta %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="216" />
        <source>not saved: %1 %2; it is left as it is</source>
        <translation>no se guardó: %1 %2; se deja como está</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="220" />
        <source>not saved: %1 is damaged (%2) and is left untouched; repair or remove it by hand, or save under another name</source>
        <translation>no se guardó: %1 está dañado (%2) y se deja intacto; repárelo o elimínelo a mano, o guarde con otro nombre</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="232" />
        <source>not saved: cannot write in %1: %2</source>
        <translation>no se guardó: no se puede escribir en %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="237" />
        <location filename="../core/profilestore.cpp" line="254" />
        <source>not saved: writing %1 failed: %2; the previous version is unchanged</source>
        <translation>no se guardó: falló la escritura de %1: %2; la versión anterior no ha cambiado</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="247" />
        <source>not saved: cannot keep the previous version of %1: %2</source>
        <translation>no se guardó: no se puede conservar la versión anterior de %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="259" />
        <source>saved, but the previous version could not become %1.bak (%2); it is in %1.bak.new</source>
        <translation>guardado, pero la versión anterior no pudo pasar a ser %1.bak (%2); está en %1.bak.new</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="273" />
        <source>%1: no such profile</source>
        <translation>%1: no existe ese perfil</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="275" />
        <source>%1 is damaged (%2) and is left untouched; repair or remove it by hand</source>
        <translation>%1 está dañado (%2) y se deja intacto; repárelo o elimínelo a mano</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="279" />
        <source>cannot remove %1: %2</source>
        <translation>no se puede eliminar %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="289" />
        <source>not imported: %1: no such file</source>
        <translation>no se importó: %1: no existe ese archivo</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="291" />
        <location filename="../core/profilestore.cpp" line="293" />
        <source>not imported: %1: %2</source>
        <translation>no se importó: %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="300" />
        <source>not imported: %1 appeared meanwhile</source>
        <translation>no se importó: %1 apareció mientras tanto</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="310" />
        <source>not exported: %1</source>
        <translation>no se exportó: %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="314" />
        <source>not exported: cannot write %1: %2</source>
        <translation>no se exportó: no se puede escribir %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="318" />
        <location filename="../core/profilestore.cpp" line="321" />
        <source>not exported: writing %1 failed: %2</source>
        <translation>no se exportó: falló la escritura de %1: %2</translation>
    </message>
</context>
<context>
    <name>spoonful::ProfileUpload</name>
    <message>
        <location filename="../core/profileupload.cpp" line="24" />
        <source>setting %1</source>
        <translation>ajuste %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="26" />
        <source>food %1 (a stand-in name while bowls trade names)</source>
        <translation>comida %1 (un nombre provisional mientras los cuencos intercambian nombres)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="28" />
        <source>food %1</source>
        <translation>comida %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="29" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="59" />
        <source>the profile is not valid: %1</source>
        <translation>el perfil no es válido: %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="63" />
        <source>Food %1: %2</source>
        <translation>Comida %1: %2</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="81" />
        <source>the cycle of bowl %1 fails: %2</source>
        <translation>el ciclo del cuenco %1 falla: %2</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="121" />
        <source>the connection is gone</source>
        <translation>se ha perdido la conexión</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="125" />
        <source>not uploaded: %1</source>
        <translation>no se envió: %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="136" />
        <source>%1 change(s) sent and saved on the robot</source>
        <translation>cambios enviados y guardados en el robot: %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="138" />
        <source>the robot did not save: %1</source>
        <translation>el robot no guardó: %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="143" />
        <source>%1 change(s) sent, not saved on the robot</source>
        <translation>cambios enviados, sin guardar en el robot: %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="167" />
        <source>%1: %2 (the robot keeps the arm and every pose above its table plane)</source>
        <translation>%1: %2 (el robot mantiene el brazo y todas las poses por encima de su plano de la mesa)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="171" />
        <source>upload stopped at %1: %2 (%3)</source>
        <translation>el envío se detuvo en %1: %2 (%3)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="195" />
        <source>%1; nothing was changed</source>
        <translation>%1; no se cambió nada</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="197" />
        <source>%1; what was sent before it is in the robot's working memory, not saved</source>
        <translation>%1; lo que se envió antes está en la memoria de trabajo del robot, sin guardar</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="208" />
        <source>%1; the %2 change(s) already made were put back</source>
        <translation>%1; se deshicieron los cambios ya hechos (%2)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="209" />
        <location filename="../core/profileupload.cpp" line="222" />
        <source>%1; only %2 of the %3 change(s) already made could be put back</source>
        <translation>%1; de los cambios ya hechos solo se pudieron deshacer %2 de %3</translation>
    </message>
</context>
<context>
    <name>spoonful::QtBluetoothBackend</name>
    <message>
        <location filename="../core/bluetoothbackend.cpp" line="94" />
        <source>the Bluetooth adapter cannot look up that device's services</source>
        <translation>el adaptador Bluetooth no puede consultar los servicios de ese dispositivo</translation>
    </message>
</context>
<context>
    <name>spoonful::RobotClient</name>
    <message>
        <location filename="../core/robotclient.cpp" line="16" />
        <source>the robot went away before it answered</source>
        <translation>el robot se desconectó antes de responder</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="18" />
        <source>the robot did not answer in time</source>
        <translation>el robot no respondió a tiempo</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="19" />
        <source>error %1: %2</source>
        <translation>error %1: %2</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="38" />
        <source>no handshake: %1</source>
        <translation>no se pudo establecer la comunicación: %1</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="45" />
        <source>This robot runs firmware %1 speaking protocol %2; this console speaks protocol %3. Update the robot's firmware (or the console) so that both match.</source>
        <translation>Este robot ejecuta el firmware %1, que habla el protocolo %2; esta consola habla el protocolo %3. Actualice el firmware del robot (o la consola) para que coincidan.</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="48" />
        <source>(unknown)</source>
        <translation>(desconocido)</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="63" />
        <source>could not read the robot's settings: %1</source>
        <translation>no se pudieron leer los ajustes del robot: %1</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="116" />
        <source>the robot stopped sending status for %1 ms</source>
        <translation>el robot lleva %1 ms sin enviar su estado</translation>
    </message>
</context>
<context>
    <name>spoonful::RobotWords</name>
    <message>
        <location filename="../core/robotwords.cpp" line="27" />
        <source>Swipe right</source>
        <translation>Barrido a la derecha</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="29" />
        <source>Swipe left</source>
        <translation>Barrido a la izquierda</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="31" />
        <source>Swipe up</source>
        <translation>Barrido hacia arriba</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="32" />
        <source>A hand held still in front of the sensor (hover)</source>
        <translation>Una mano quieta ante el sensor</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="36" />
        <source>Switch %1 held: the arm stops</source>
        <translation>Pulsador %1 mantenido: el brazo se detiene</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="37" />
        <source>Switch %1 pressed</source>
        <translation>Pulsador %1 pulsado</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/robotwords.cpp" line="39" />
        <source>A bounce on switch %1 was filtered (%n contact changes)</source>
        <translation>
            <numerusform>Se filtró un rebote en el pulsador %1 (%n cambio de contacto)</numerusform>
            <numerusform>Se filtró un rebote en el pulsador %1 (%n cambios de contacto)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="43" />
        <source>Bowl %1 offered: %2</source>
        <translation>Cuenco %1 ofrecido: %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="46" />
        <source>Bowl %1 selected: %2</source>
        <translation>Cuenco %1 elegido: %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="49" />
        <source>Serving bowl %1: %2</source>
        <translation>Sirviendo el cuenco %1: %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="52" />
        <source>The scan stopped offering bowls: a press starts it again</source>
        <translation>El recorrido dejó de ofrecer cuencos: una pulsación lo vuelve a empezar</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="56" />
        <source>Gesture ignored: the spoon is at the mouth or on its way there</source>
        <translation>Gesto ignorado: la cuchara está en la boca o va hacia ella</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="58" />
        <source>Ignored: the arm is busy (a long press still stops it)</source>
        <translation>Ignorado: el brazo está ocupado (una pulsación larga lo sigue deteniendo)</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="60" />
        <source>Bowl %1 was not served: %2</source>
        <translation>El cuenco %1 no se sirvió: %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="74" />
        <source>No error</source>
        <translation>Sin error</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="76" />
        <source>The robot does not know that command or setting</source>
        <translation>El robot no conoce esa orden o ese ajuste</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="78" />
        <source>The command was not written as the robot expects</source>
        <translation>La orden no está escrita como el robot espera</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="80" />
        <source>A value is outside what the robot allows (joint limits included)</source>
        <translation>Un valor está fuera de lo que el robot permite (límites de las articulaciones incluidos)</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="83" />
        <source>The line was too long for the robot</source>
        <translation>La línea era demasiado larga para el robot</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="85" />
        <source>The line held a character the robot does not take</source>
        <translation>La línea llevaba un carácter que el robot no acepta</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="88" />
        <source>The robot understood no food and no command</source>
        <translation>El robot no entendió ninguna comida ni ninguna orden</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="90" />
        <source>The words name two foods equally well: the robot moves nothing</source>
        <translation>Las palabras nombran dos comidas por igual: el robot no mueve nada</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="93" />
        <source>The arm is busy with a cycle or a move: stop it first</source>
        <translation>El brazo está ocupado con un ciclo o un movimiento: párelo antes</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="96" />
        <source>The face sensor is not working: the arm does not go to the mouth</source>
        <translation>El sensor de la cara no funciona: el brazo no va a la boca</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="99" />
        <source>The robot is still starting up</source>
        <translation>El robot aún está arrancando</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="101" />
        <source>The spoon would go below the table</source>
        <translation>La cuchara bajaría por debajo de la mesa</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="103" />
        <source>The robot's memory did not keep what was written</source>
        <translation>La memoria del robot no guardó lo que se escribió</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="106" />
        <source>There is nothing to resume</source>
        <translation>No hay nada que reanudar</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="108" />
        <source>Part of the line was lost on the way: the robot ignored it</source>
        <translation>Parte de la línea se perdió por el camino: el robot la ignoró</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="111" />
        <source>The person is at the spoon: the arm waits until they have drawn back</source>
        <translation>La persona está en la cuchara: el brazo espera a que se haya retirado</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="114" />
        <source>That name cannot be a food: it must hold a letter, be no command word such as "stop" or "resume", and differ from the other bowls' names</source>
        <translation>Ese nombre no puede ser una comida: debe llevar una letra, no ser una orden como «stop» o «resume» y ser distinto de los nombres de los otros cuencos</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="118" />
        <source>Locked: enter the caregiver code</source>
        <translation>Bloqueado: introduzca el código de cuidador</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="120" />
        <source>That is not the caregiver code; each wrong code makes the next try wait longer</source>
        <translation>Ese no es el código de cuidador; cada código erróneo alarga la espera del siguiente intento</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="123" />
        <source>Too soon after a wrong code: wait a little, then try again</source>
        <translation>Demasiado pronto tras un código erróneo: espere un poco y vuelva a intentarlo</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="126" />
        <source>The robot answered error %1, which this console does not know</source>
        <translation>El robot respondió con el error %1, que esta consola no conoce</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="136" />
        <source>The robot went away before it answered</source>
        <translation>El robot se desconectó antes de responder</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="138" />
        <source>The robot did not answer in time</source>
        <translation>El robot no respondió a tiempo</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="152" />
        <source>The arm stopped short of the mouth: the face is closer than the taught mouth</source>
        <translation>El brazo se paró antes de la boca: la cara está más cerca que la boca enseñada</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="154" />
        <source>The arm stopped</source>
        <translation>El brazo se paró</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="156" />
        <source>The arm carries on</source>
        <translation>El brazo continúa</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="158" />
        <source>The robot was reset: it holds where it is</source>
        <translation>El robot se reinició: se queda donde está</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="160" />
        <source>The arm stopped: the spoon would have gone below the table</source>
        <translation>El brazo se paró: la cuchara habría bajado por debajo de la mesa</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="162" />
        <source>Jogging stopped: the jog commands stopped coming</source>
        <translation>El movimiento manual se paró: dejaron de llegar las órdenes</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="165" />
        <source>The robot restarted after a fault: the arm holds where it was</source>
        <translation>El robot volvió a arrancar tras un fallo: el brazo se queda donde estaba</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="167" />
        <source>The robot restarted: the arm holds where it was</source>
        <translation>El robot volvió a arrancar: el brazo se queda donde estaba</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="168" />
        <source>The robot was switched on</source>
        <translation>El robot se encendió</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="171" />
        <source>Bowl %1: the face is closer than the taught mouth, so the spoon stopped there</source>
        <translation>Cuenco %1: la cara está más cerca que la boca enseñada, así que la cuchara se paró ahí</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="173" />
        <source>Bowl %1: the spoonful was abandoned</source>
        <translation>Cuenco %1: se abandonó la cucharada</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="175" />
        <source>Bowl %1: nobody came to the spoon in time; the arm goes back</source>
        <translation>Cuenco %1: nadie llegó a la cuchara a tiempo; el brazo vuelve</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="187" />
        <source>Switch %1</source>
        <translation>Pulsador %1</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="189" />
        <source>Gesture sensor</source>
        <translation>Sensor de gestos</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="191" />
        <source>Scan</source>
        <translation>Recorrido</translation>
    </message>
</context>
<context>
    <name>spoonful::SafeFile</name>
    <message>
        <location filename="../core/safefile.cpp" line="21" />
        <source>system error</source>
        <translation>error del sistema</translation>
    </message>
</context>
<context>
    <name>spoonful::SerialLink</name>
    <message>
        <location filename="../core/seriallink.cpp" line="43" />
        <source>No serial port given: type the port's name, e.g. /dev/ttyACM0, /dev/ttyUSB0 or /dev/rfcomm0.</source>
        <translation>No se ha indicado ningún puerto serie: escriba el nombre del puerto, p. ej. /dev/ttyACM0, /dev/ttyUSB0 o /dev/rfcomm0.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="122" />
        <source>The connection on %1 was lost (%2): was the cable unplugged, the robot switched off, or the Bluetooth link dropped?</source>
        <translation>Se perdió la conexión en %1 (%2): ¿se desenchufó el cable, se apagó el robot o se cortó el enlace Bluetooth?</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="144" />
        <source>%1 is busy: another program has the port (a serial monitor? ModemManager?). Close it and try again.</source>
        <translation>%1 está ocupado: otro programa tiene el puerto abierto (¿un monitor serie? ¿ModemManager?). Ciérrelo y vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="149" />
        <source>There is no serial port %1: is the robot plugged in and switched on? (For Bluetooth through /dev/rfcomm0, bind it first: see docs/links.md.)</source>
        <translation>No existe el puerto serie %1: ¿está el robot enchufado y encendido? (Para Bluetooth mediante /dev/rfcomm0, vincúlelo antes: vea docs/links.md.)</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="157" />
        <source>You may not open %1: add yourself to the dialout group: sudo usermod -aG dialout $USER, then log in again.</source>
        <translation>No tiene permiso para abrir %1: añádase al grupo dialout: sudo usermod -aG dialout $USER, y vuelva a iniciar sesión.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="164" />
        <source>%1 is not a serial port (%2).</source>
        <translation>%1 no es un puerto serie (%2).</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="165" />
        <source>%1 refused the line settings (baud rate, 8N1, no flow control): %2.</source>
        <translation>%1 rechazó la configuración de la línea (velocidad, 8N1, sin control de flujo): %2.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="170" />
        <source>Could not open %1: %2.</source>
        <translation>No se pudo abrir %1: %2.</translation>
    </message>
</context>
<context>
    <name>spoonful::SimLink</name>
    <message>
        <location filename="../core/simlink.cpp" line="85" />
        <source>simulated robot</source>
        <translation>robot simulado</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechConfirmation</name>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="17" />
        <source>No speech engine is installed, so confirmations are not spoken (install qt6-speech-speechd-plugin and speech-dispatcher-espeak-ng).</source>
        <translation>No hay ningún motor de voz instalado, así que las confirmaciones no se dicen en voz alta (instale qt6-speech-speechd-plugin y speech-dispatcher-espeak-ng).</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="23" />
        <source>The speech engine did not start, so confirmations are not spoken.</source>
        <translation>El motor de voz no se puso en marcha, así que las confirmaciones no se dicen en voz alta.</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="28" />
        <source>This console was built without Qt TextToSpeech, so confirmations are not spoken.</source>
        <translation>Esta consola se compiló sin Qt TextToSpeech, así que las confirmaciones no se dicen en voz alta.</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="39" />
        <source>Serving %1</source>
        <translation>Sirviendo %1</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="44" />
        <source>Bowl %1, %2</source>
        <extracomment>a switch, a swipe or the scan chose a bowl: its number, then its food ("Bowl 2, soup")</extracomment>
        <translation>Cuenco %1, %2</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="49" />
        <source>Not served</source>
        <extracomment>a serve by switch, scan or hover was refused; the screen says why</extracomment>
        <translation>No servido</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="51" />
        <source>Stopped</source>
        <translation>Parado</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="53" />
        <source>Carrying on</source>
        <translation>Continuando</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechListener</name>
    <message>
        <location filename="../core/speechlistener.cpp" line="73" />
        <source>The recogniser cannot hear %1: no pronunciation is known. Rename the food, or add a line such as "%2  S UW P" to %3 (docs/speech.md).</source>
        <translation>El reconocedor no puede oír %1: no se conoce ninguna pronunciación. Cambie el nombre de la comida o añada una línea como "%2  S UW P" a %3 (docs/speech.md).</translation>
    </message>
    <message>
        <location filename="../core/speechlistener.cpp" line="128" />
        <source>Connect a robot first: the recogniser listens for its food names.</source>
        <translation>Conecte primero un robot: el reconocedor escucha sus nombres de comida.</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechRecognizer</name>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="37" />
        <source>Cannot write the speech grammar: %1</source>
        <translation>No se puede escribir la gramática de voz: %1</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="99" />
        <source>The speech recogniser did not start with the grammar (model in %1)</source>
        <translation>El reconocedor de voz no arrancó con la gramática (modelo en %1)</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="328" />
        <source>The US English speech model is not installed (%1): install pocketsphinx-en-us.</source>
        <translation>El modelo de voz de inglés de EE. UU. no está instalado (%1): instale pocketsphinx-en-us.</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="347" />
        <source>The pronouncing dictionary cannot be read: %1</source>
        <translation>No se puede leer el diccionario de pronunciación: %1</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="362" />
        <source>This console was built without speech recognition: install libpocketsphinx-dev and pocketsphinx-en-us and build it again.</source>
        <translation>Esta consola se compiló sin reconocimiento de voz: instale libpocketsphinx-dev y pocketsphinx-en-us y vuelva a compilarla.</translation>
    </message>
</context>
<context>
    <name>spoonful::TaughtCycle</name>
    <message>
        <location filename="../core/taughtcycle.cpp" line="53" />
        <source>%1 (new)</source>
        <translation>%1 (nueva)</translation>
    </message>
    <message>
        <location filename="../core/taughtcycle.cpp" line="86" />
        <source>there is no such pose slot</source>
        <translation>no existe esa pose</translation>
    </message>
    <message>
        <location filename="../core/taughtcycle.cpp" line="92" />
        <source>bowl %1: %2</source>
        <translation>cuenco %1: %2</translation>
    </message>
</context>
<context>
    <name>spoonful::WavFileInput</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="170" />
        <source>Cannot read %1: %2</source>
        <translation>No se puede leer %1: %2</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="193" />
        <source>%1 is not a 16-bit PCM WAV file.</source>
        <translation>%1 no es un archivo WAV PCM de 16 bits.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::ArmView</name>
    <message>
        <location filename="../app/armview.cpp" line="25" />
        <source>Arm drawing</source>
        <translation>Dibujo del brazo</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="26" />
        <source>The arm seen from the side and from above, with the spoon and the taught poses</source>
        <translation>El brazo visto de lado y desde arriba, con la cuchara y las poses enseñadas</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="28" />
        <source>Side view: the arm's own plane (reach against height). Top view: seen from above. Faint dots are the taught poses.</source>
        <translation>Vista lateral: el plano propio del brazo (alcance frente a altura). Vista superior: vista desde arriba. Los puntos tenues son las poses enseñadas.</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="104" />
        <source>rest</source>
        <translation>reposo</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="106" />
        <source>mouth</source>
        <translation>boca</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="109" />
        <source>bowl %1 approach</source>
        <translation>cuenco %1: aproximación</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="110" />
        <source>bowl %1 dip</source>
        <translation>cuenco %1: inmersión</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="111" />
        <source>bowl %1 scoop</source>
        <translation>cuenco %1: recogida</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="112" />
        <source>bowl %1 lift</source>
        <translation>cuenco %1: elevación</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="62" />
        <source>Side view</source>
        <translation>Vista lateral</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="106" />
        <source>table</source>
        <translation>mesa</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="129" />
        <source>dip</source>
        <translation>inmersión</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="130" />
        <source>lift</source>
        <translation>elevación</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="154" />
        <source>Waiting for the arm's position</source>
        <translation>Esperando la posición del brazo</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="188" />
        <source>5 in</source>
        <translation>5 pulg.</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="188" />
        <source>100 mm</source>
        <translation>100 mm</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="204" />
        <source>Top view</source>
        <translation>Vista superior</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="245" />
        <source>bowl %1</source>
        <translation>cuenco %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::BluetoothScan</name>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="25" />
        <source>The search took too long and was stopped. Switch the robot on, make sure no phone is connected to it, and search again.</source>
        <translation>La búsqueda tardaba demasiado y se ha detenido. Encienda el robot, compruebe que no hay ningún teléfono conectado a él y busque de nuevo.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="74" />
        <source>%1 is not paired.</source>
        <translation>%1 no está emparejado.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="76" />
        <source>Paired with %1. Now press Connect.</source>
        <translation>Emparejado con %1. Ahora pulse Conectar.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="82" />
        <source>Pairing failed. Check that the robot is on and near, that its PIN is 1234 (the HC-06's default), or pair it in the system's Bluetooth settings instead.</source>
        <translation>El emparejamiento ha fallado. Compruebe que el robot está encendido y cerca y que su PIN es 1234 (el de fábrica del HC-06), o empareje desde los ajustes Bluetooth del sistema.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="88" />
        <source>Bluetooth reported an error. Check that Bluetooth is switched on, then try again.</source>
        <translation>El Bluetooth ha informado de un error. Compruebe que está activado y vuelva a intentarlo.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="95" />
        <source>This computer has no Bluetooth adapter, or it is switched off. Plug in an adapter or switch Bluetooth on; a USB cable to the robot (Serial port) or the simulated robot work without one.</source>
        <translation>Este ordenador no tiene adaptador Bluetooth, o está apagado. Conecte un adaptador o active el Bluetooth; un cable USB al robot (Puerto serie) o el robot simulado funcionan sin él.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="106" />
        <source>Bluetooth is switched off on this computer. Switch it on (in the system settings, or: bluetoothctl power on), then search again.</source>
        <translation>El Bluetooth está desactivado en este ordenador. Actívelo (en los ajustes del sistema, o con: bluetoothctl power on) y busque de nuevo.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="136" />
        <source>Bluetooth is switched off on this computer. Switch it on, then search again.</source>
        <translation>El Bluetooth está desactivado en este ordenador. Actívelo y busque de nuevo.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="140" />
        <source>This computer has no Bluetooth adapter, or it is switched off. Plug in an adapter or switch Bluetooth on.</source>
        <translation>Este ordenador no tiene adaptador Bluetooth, o está apagado. Conecte un adaptador o active el Bluetooth.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="145" />
        <source>The Bluetooth search failed (%1). Try again; if it keeps failing, pair the robot in the system's Bluetooth settings.</source>
        <translation>La búsqueda Bluetooth ha fallado (%1). Vuelva a intentarlo; si sigue fallando, empareje el robot desde los ajustes Bluetooth del sistema.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="159" />
        <source>Searching for Bluetooth devices (about 15 s). Switch the robot on; its module is usually called HC-06.</source>
        <translation>Buscando dispositivos Bluetooth (unos 15 s). Encienda el robot; su módulo suele llamarse HC-06.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/bluetoothscan.cpp" line="214" />
        <source>%n other device(s) (phones, headsets...) offer no serial port and are not listed.</source>
        <translation>
            <numerusform>%n dispositivo más (teléfono, auriculares...) no ofrece puerto serie y no aparece en la lista.</numerusform>
            <numerusform>%n dispositivos más (teléfonos, auriculares...) no ofrecen puerto serie y no aparecen en la lista.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="217" />
        <source>No Bluetooth device answered. Switch the robot on, keep it within a few metres, make sure no phone is connected to it, and search again.</source>
        <translation>Ningún dispositivo Bluetooth ha respondido. Encienda el robot, manténgalo a pocos metros, compruebe que no hay ningún teléfono conectado a él y busque de nuevo.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/bluetoothscan.cpp" line="219" />
        <source>Search finished: %n device(s) found. Choose the robot, pair it if it is not paired yet, then connect.</source>
        <translation>
            <numerusform>Búsqueda terminada: se ha encontrado %n dispositivo. Elija el robot, emparéjelo si aún no lo está y conéctese.</numerusform>
            <numerusform>Búsqueda terminada: se han encontrado %n dispositivos. Elija el robot, emparéjelo si aún no lo está y conéctese.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="238" />
        <source>Choose a device to pair first.</source>
        <translation>Elija primero el dispositivo que quiere emparejar.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="253" />
        <source>Now press Connect.</source>
        <translation>Ahora pulse Conectar.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="262" />
        <source>A PIN is 1 to 16 letters or digits, without spaces (the HC-06's is 1234 unless it was changed).</source>
        <translation>Un PIN tiene de 1 a 16 letras o dígitos, sin espacios (el del HC-06 es 1234 salvo que se haya cambiado).</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="268" />
        <source>A pairing is already under way: wait for it to finish.</source>
        <translation>Ya hay un emparejamiento en curso: espere a que termine.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="275" />
        <source>Pairing with %1 (PIN %2)...</source>
        <translation>Emparejando con %1 (PIN %2)...</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::ConnectPanel</name>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="80" />
        <source>Type or choose the robot's Bluetooth address first (six pairs of hex digits, e.g. 98:D3:31:FB:2C:11).</source>
        <translation>Escriba o elija primero la dirección Bluetooth del robot (seis pares de dígitos hexadecimales, p. ej. 98:D3:31:FB:2C:11).</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="123" />
        <source>Connection</source>
        <translation>Conexión</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="124" />
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="125" />
        <source>Disconnect from the robot</source>
        <translation>Desconectar del robot</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="126" />
        <source>Close the connection; the console stops trying to reconnect</source>
        <translation>Cierra la conexión; la consola deja de intentar reconectar</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="128" />
        <source>Connection problem</source>
        <translation>Problema de conexión</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="129" />
        <source>Connection state</source>
        <translation>Estado de la conexión</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="130" />
        <source>Connection details</source>
        <translation>Detalles de la conexión</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="131" />
        <source>&amp;Go to the module's set-up</source>
        <translation>Ir a la confi&amp;guración del módulo</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="132" />
        <source>Go to the HC-06 set-up</source>
        <translation>Ir a la configuración del HC-06</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="133" />
        <source>Factory PIN warning</source>
        <translation>Aviso de PIN de fábrica</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="134" />
        <source>At start-up, connect &amp;to:</source>
        <translation>Al iniciar, conectar &amp;a:</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="142" />
        <source>the simulated robot</source>
        <translation>el robot simulado</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="143" />
        <source>the last robot used</source>
        <translation>el último robot usado</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="144" />
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="146" />
        <source>What to connect to at start-up</source>
        <translation>A qué conectarse al iniciar</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="32" />
        <source>Simulated robot</source>
        <translation>Robot simulado</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="33" />
        <source>The robot's own firmware running on this computer, with a simulated arm, sensor and person: try everything without hardware.</source>
        <translation>El propio firmware del robot ejecutándose en este ordenador, con un brazo, un sensor y una persona simulados: pruébelo todo sin hardware.</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="35" />
        <source>Connect to the &amp;simulated robot</source>
        <translation>Conectar al robot &amp;simulado</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="36" />
        <source>Connect to the simulated robot</source>
        <translation>Conectar al robot simulado</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="96" />
        <source>Serial port (USB cable, /dev/rfcomm0)</source>
        <translation>Puerto serie (cable USB, /dev/rfcomm0)</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="97" />
        <source>Serial ports found</source>
        <translation>Puertos serie encontrados</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="99" />
        <source>Refresh the list of serial ports</source>
        <translation>Actualizar la lista de puertos serie</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="100" />
        <source>&amp;Port:</source>
        <translation>&amp;Puerto:</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="101" />
        <source>/dev/ttyACM0, /dev/rfcomm0, /dev/pts/3 ...</source>
        <translation>/dev/ttyACM0, /dev/rfcomm0, /dev/pts/3 ...</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="102" />
        <source>Serial port path</source>
        <translation>Ruta del puerto serie</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="103" />
        <source>Any serial device, pseudo-terminals and /dev/rfcomm0 included; Enter connects</source>
        <translation>Cualquier dispositivo serie, incluidos los pseudoterminales y /dev/rfcomm0; Intro conecta</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="104" />
        <source>&amp;Baud rate:</source>
        <translation>Velocidad (&amp;baudios):</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="105" />
        <source>Baud rate</source>
        <translation>Velocidad en baudios</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="107" />
        <source>Connect to the serial port</source>
        <translation>Conectar al puerto serie</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="108" />
        <source>Serial port status</source>
        <translation>Estado del puerto serie</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="150" />
        <source>Bluetooth (HC-06)</source>
        <translation>Bluetooth (HC-06)</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="98" />
        <source>Re&amp;fresh list</source>
        <translation>Actuali&amp;zar lista</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="106" />
        <source>Connect to this p&amp;ort</source>
        <translation>C&amp;onectar a este puerto</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="180" />
        <source>Stop sear&amp;ching</source>
        <translation>Detener la bús&amp;queda</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="180" />
        <source>Search for devi&amp;ces</source>
        <translation>Bus&amp;car dispositivos</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="181" />
        <source>Stop the Bluetooth search</source>
        <translation>Detener la búsqueda Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="182" />
        <source>Search for Bluetooth devices</source>
        <translation>Buscar dispositivos Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="152" />
        <source>Bluetooth devices found</source>
        <translation>Dispositivos Bluetooth encontrados</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="153" />
        <source>Addr&amp;ess:</source>
        <translation>Dir&amp;ección:</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="154" />
        <source>98:D3:31:FB:2C:11</source>
        <translation>98:D3:31:FB:2C:11</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="155" />
        <source>Bluetooth address</source>
        <translation>Dirección Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="156" />
        <source>P&amp;IN:</source>
        <translation>P&amp;IN:</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="158" />
        <source>The module's PIN</source>
        <translation>El PIN del módulo</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="159" />
        <source>The PIN the robot's module asks for when pairing: 1234 unless it was changed at set-up</source>
        <translation>El PIN que pide el módulo del robot al emparejar: 1234 salvo que se haya cambiado durante la configuración</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="160" />
        <source>P&amp;air</source>
        <translation>E&amp;mparejar</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="161" />
        <source>Pair with the Bluetooth device</source>
        <translation>Emparejar con el dispositivo Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="162" />
        <source>Co&amp;nnect</source>
        <translation>Co&amp;nectar</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="163" />
        <source>Connect over Bluetooth</source>
        <translation>Conectar por Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="164" />
        <source>Bluetooth status</source>
        <translation>Estado del Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="166" />
        <source>Pair the robot's module once (PIN 1234), then connect.</source>
        <translation>Empareje el módulo del robot una vez (PIN 1234) y después conéctese.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="130" />
        <source>Type the serial port's name first, e.g. /dev/ttyACM0, /dev/ttyUSB0 or /dev/rfcomm0.</source>
        <translation>Escriba primero el nombre del puerto serie, p. ej. /dev/ttyACM0, /dev/ttyUSB0 o /dev/rfcomm0.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="144" />
        <source>That is not a Bluetooth address: it has six pairs of hex digits, e.g. 98:D3:31:FB:2C:11.</source>
        <translation>Eso no es una dirección Bluetooth: tiene seis pares de dígitos hexadecimales, p. ej. 98:D3:31:FB:2C:11.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="188" />
        <source>This robot's Bluetooth module may still have its factory PIN 1234 (this console has not seen it changed): any phone nearby can pair with it and move the arm. Give it its own PIN in the HC-06 set-up.</source>
        <translation>Puede que el módulo Bluetooth de este robot aún tenga su PIN de fábrica 1234 (esta consola no ha visto que se cambiara): cualquier teléfono cercano puede emparejarse con él y mover el brazo. Dele un PIN propio en la configuración del HC-06.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="280" />
        <source>Disconnected</source>
        <translation>Desconectado</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="282" />
        <source>Connecting</source>
        <translation>Conectando</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="284" />
        <source>Handshaking</source>
        <translation>Negociando</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="286" />
        <source>Syncing</source>
        <translation>Sincronizando</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="288" />
        <source>Ready</source>
        <translation>Listo</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="290" />
        <source>Incompatible</source>
        <translation>Incompatible</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="302" />
        <source>Not connected. Choose a robot below.</source>
        <translation>Sin conexión. Elija un robot abajo.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/connectpanel.cpp" line="306" />
        <source>Trying %1 again in %n s (attempt %2).</source>
        <translation>
            <numerusform>Nuevo intento con %1 dentro de %n s (intento %2).</numerusform>
            <numerusform>Nuevo intento con %1 dentro de %n s (intento %2).</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="309" />
        <source>%1 is closed.</source>
        <translation>%1 está cerrado.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="312" />
        <source>Opening %1 ...</source>
        <translation>Abriendo %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="314" />
        <source>Checking which firmware %1 runs ...</source>
        <translation>Comprobando qué firmware ejecuta %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="316" />
        <source>Reading the settings and poses of %1 ...</source>
        <translation>Leyendo los ajustes y las posturas de %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="318" />
        <source>Connected to %1, firmware %2.</source>
        <translation>Conectado a %1, firmware %2.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="320" />
        <source>The console sends nothing to %1: its firmware speaks another protocol.</source>
        <translation>La consola no envía nada a %1: su firmware habla otro protocolo.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="329" />
        <location filename="../app/connectpanel.cpp" line="330" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="345" />
        <source>Nothing will be sent to this robot until its firmware matches.</source>
        <translation>No se enviará nada a este robot hasta que su firmware coincida.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="347" />
        <source>The console keeps trying by itself. To use another robot, choose it below.</source>
        <translation>La consola sigue intentándolo por sí sola. Para usar otro robot, elíjalo abajo.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="350" />
        <source>Choose a robot below to try again.</source>
        <translation>Elija un robot abajo para volver a intentarlo.</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="153" />
        <source>No serial ports found. Plug in the robot's USB cable and refresh, or type a port below.</source>
        <translation>No se han encontrado puertos serie. Conecte el cable USB del robot y actualice, o escriba un puerto abajo.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="123" />
        <source>Search stopped.</source>
        <translation>Búsqueda detenida.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="194" />
        <location filename="../app/bluetoothbox.cpp" line="199" />
        <source>(no name)</source>
        <translation>(sin nombre)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="195" />
        <source>(your robot, paired before)</source>
        <translation>(su robot, emparejado antes)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="202" />
        <source>(paired)</source>
        <translation>(emparejado)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="204" />
        <source>- your robot</source>
        <translation>- su robot</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="206" />
        <source>- probably the robot</source>
        <translation>- probablemente el robot</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="90" />
        <source>A module name is 1 to 20 letters, digits or signs, without spaces or accents.</source>
        <translation>El nombre del módulo tiene de 1 a 20 letras, cifras o signos, sin espacios ni acentos.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="99" />
        <source>A PIN is 4 digits.</source>
        <translation>El PIN tiene 4 cifras.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="129" />
        <source>Type the USB-serial adapter's port first, e.g. /dev/ttyUSB0.</source>
        <translation>Escriba primero el puerto del adaptador USB-serie, p. ej. /dev/ttyUSB0.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="157" />
        <source>Talking to the module (it answers after a pause of about a second per command)...</source>
        <translation>Hablando con el módulo (responde tras una pausa de un segundo por orden)...</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="185" />
        <source>Set up the Bluetooth module (HC-06, over a USB-serial adapter)</source>
        <translation>Configurar el módulo Bluetooth (HC-06, con un adaptador USB-serie)</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="186" />
        <source>The module still has its factory PIN 1234: any phone nearby can pair with the robot and command the arm. Give it a PIN of its own here (docs/hc06.md has the wiring).</source>
        <translation>El módulo aún tiene su PIN de fábrica 1234: cualquier teléfono cercano puede emparejarse con el robot y mandar el brazo. Dele aquí un PIN propio (docs/hc06.md explica el cableado).</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="189" />
        <source>Adap&amp;ter:</source>
        <translation>Adap&amp;tador:</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="190" />
        <source>The USB-serial adapter's port</source>
        <translation>El puerto del adaptador USB-serie</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="191" />
        <source>Find modu&amp;le</source>
        <translation>Buscar mó&amp;dulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="192" />
        <source>Find the module's baud rate and commands</source>
        <translation>Averiguar la velocidad y las órdenes del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="193" />
        <source>Na&amp;me:</source>
        <translation>No&amp;mbre:</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="194" />
        <source>New module name</source>
        <translation>Nuevo nombre del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="195" />
        <source>Rename</source>
        <translation>Renombrar</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="196" />
        <source>Rename the module</source>
        <translation>Renombrar el módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="197" />
        <source>Ne&amp;w PIN:</source>
        <translation>&amp;Nuevo PIN:</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="198" />
        <source>New module PIN</source>
        <translation>Nuevo PIN del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="199" />
        <source>Set PIN</source>
        <translation>Cambiar PIN</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="200" />
        <source>Set the module's PIN</source>
        <translation>Cambiar el PIN del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="201" />
        <source>Ba&amp;ud:</source>
        <translation>Ba&amp;udios:</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="202" />
        <source>The module's new baud rate</source>
        <translation>La nueva velocidad del módulo en baudios</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="203" />
        <source>Set baud</source>
        <translation>Cambiar velocidad</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="204" />
        <source>Set the module's baud rate</source>
        <translation>Cambiar la velocidad del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="205" />
        <source>Module set-up status</source>
        <translation>Estado de la configuración del módulo</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="207" />
        <source>Take the module off the robot's D0/D1 and wire it to a USB-serial adapter; nothing may be connected to it over Bluetooth (its light blinks).</source>
        <translation>Desconecte el módulo de D0/D1 del robot y conéctelo a un adaptador USB-serie; no debe haber nada conectado a él por Bluetooth (su luz parpadea).</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="125" />
        <source>First steps with a new robot (%1 of %2 done)</source>
        <translation>Primeros pasos con un robot nuevo (%1 de %2 hechos)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="141" />
        <source>done</source>
        <translation>hecho</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="141" />
        <source>to do</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="148" />
        <source>Connect to the robot (below)</source>
        <translation>Conectarse al robot (abajo)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="149" />
        <source>Name the bowls' foods (Teach)</source>
        <translation>Poner nombre a las comidas de los cuencos (Enseñar)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="150" />
        <source>Teach the mouth pose (Teach)</source>
        <translation>Enseñar la pose de la boca (Enseñar)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="151" />
        <source>Teach each bowl's poses (Teach)</source>
        <translation>Enseñar las poses de cada cuenco (Enseñar)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="152" />
        <source>Try a whole cycle slowly (Teach)</source>
        <translation>Probar despacio un ciclo completo (Enseñar)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="153" />
        <source>Keep it on the robot (save to its memory)</source>
        <translation>Conservarlo en el robot (guardar en su memoria)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="155" />
        <source>Set the caregiver code (Settings, Setup lock), so only you can change the robot</source>
        <translation>Fijar el código de cuidador (Ajustes, Bloqueo de la configuración), para que solo usted pueda cambiar el robot</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="156" />
        <source>Give the Bluetooth module its own PIN (HC-06 set-up, below)</source>
        <translation>Dar al módulo Bluetooth un PIN propio (configuración del HC-06, abajo)</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::FoodNameFields</name>
    <message>
        <location filename="../app/foodnamefields.cpp" line="35" />
        <source>Bowl %1: not taken: %2.</source>
        <translation>Cuenco %1: no admitido: %2.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="90" />
        <source>Bowl %1: %2.</source>
        <translation>Cuenco %1: %2.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="96" />
        <source>Bowl %1: kept as the robot hears it, "%2": lower case, no accents.</source>
        <translation>Cuenco %1: guardado como lo oye el robot, «%2»: en minúsculas, sin acentos.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="114" />
        <location filename="../core/profilewords.cpp" line="85" />
        <source>Food in bowl %1</source>
        <translation>Comida del cuenco %1</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="116" />
        <source>Bowl %1:</source>
        <translation>Cuenco %1:</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="117" />
        <source>Up to %1 letters a-z, spaces and hyphens; not a command word such as "stop", and not another bowl's name. Enter sends the changed names</source>
        <translation>Hasta %1 letras a-z, espacios y guiones; ninguna orden como «stop» y no el nombre de otro cuenco. Intro envía los nombres cambiados</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="121" />
        <source>Food in bowl %1:</source>
        <translation>Comida del cuenco %1:</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="122" />
        <source>How the person orders this bowl: up to %1 letters a-z, spaces and hyphens, no command word such as "stop", not another bowl's name</source>
        <translation>Cómo pide la persona este cuenco: hasta %1 letras a-z, espacios y guiones, ninguna orden como «stop», no el nombre de otro cuenco</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::InputEventsView</name>
    <message>
        <location filename="../app/inputeventsview.cpp" line="109" />
        <source>Switches and gestures</source>
        <translation>Pulsadores y gestos</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="110" />
        <source>Input events</source>
        <translation>Eventos de entrada</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>Time</source>
        <translation>Hora</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>Source</source>
        <translation>Origen</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>What happened</source>
        <translation>Qué pasó</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="112" />
        <source>Latest input events</source>
        <translation>Últimos eventos de entrada</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="114" />
        <source>What the switches, the gesture sensor and the scan did, latest first, including bounces that were filtered</source>
        <translation>Lo que hicieron los pulsadores, el sensor de gestos y el recorrido, lo último primero, incluidos los rebotes filtrados</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="116" />
        <source>Press a switch or move a hand in front of the sensor: each event shows here</source>
        <translation>Pulse un pulsador o mueva una mano ante el sensor: cada evento aparece aquí</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::InputTryBox</name>
    <message>
        <location filename="../app/inputtrybox.cpp" line="122" />
        <source>The robot did not take the mode: %1</source>
        <translation>El robot no aceptó el modo: %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="171" />
        <source>Try each way of choosing on the simulated robot: hold a switch button as you would hold the switch, or move a hand in front of its sensor.</source>
        <translation>Pruebe cada forma de elegir en el robot simulado: mantenga un botón de pulsador como mantendría el pulsador, o mueva una mano ante su sensor.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="173" />
        <source>Trying the switches and gestures from here needs the simulated robot (Connect tab). On this robot, press its switches or move a hand in front of its sensor: the events show above.</source>
        <translation>Probar los pulsadores y gestos desde aquí necesita el robot simulado (pestaña Conectar). En este robot, pulse sus pulsadores o mueva una mano ante su sensor: los eventos aparecen arriba.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="188" />
        <source>Switch 1 steps to the next bowl, switch 2 serves it.</source>
        <translation>El pulsador 1 pasa al cuenco siguiente, el pulsador 2 lo sirve.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="190" />
        <source>Press switch 1 to start the scan, and again while it offers the bowl you want.</source>
        <translation>Pulse el pulsador 1 para empezar el recorrido, y otra vez mientras ofrece el cuenco que quiere.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="192" />
        <source>Swipe to choose a bowl, then hover to serve it.</source>
        <translation>Haga un barrido para elegir un cuenco y mantenga la mano quieta para servirlo.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="194" />
        <source>The robot takes no switch or gesture now: choose a mode to try.</source>
        <translation>El robot no acepta ahora ni pulsadores ni gestos: elija un modo para probar.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="196" />
        <source>A click is a short press; holding a switch for %1 s stops the arm, even mid-move.</source>
        <translation>Un clic es una pulsación corta; mantener un pulsador %1 s detiene el brazo, incluso en pleno movimiento.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="207" />
        <source>Trying the inputs</source>
        <translation>Probar las entradas</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="208" />
        <source>&amp;Mode on the robot:</source>
        <translation>&amp;Modo en el robot:</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="209" />
        <location filename="../app/inputtrybox.cpp" line="210" />
        <source>Mode on the robot</source>
        <translation>Modo en el robot</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="211" />
        <source>How the mode works</source>
        <translation>Cómo funciona el modo</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="212" />
        <source>Trying message</source>
        <translation>Mensaje de la prueba</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="213" />
        <source>Set on the simulated robot to try it; Keep on the robot or Settings &gt; Upload keeps it</source>
        <translation>Se pone en el robot simulado para probarlo; «Conservar en el robot» o Ajustes &gt; «Enviar al robot» lo conserva</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="214" />
        <source>No switches, no gestures</source>
        <translation>Sin pulsadores ni gestos</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="214" />
        <source>Two switches: step and serve</source>
        <translation>Dos pulsadores: pasar y servir</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>One switch, scanning</source>
        <translation>Un pulsador, con recorrido</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>Gestures</source>
        <translation>Gestos</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>Two switches and gestures</source>
        <translation>Dos pulsadores y gestos</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="216" />
        <source>One switch scanning, and gestures</source>
        <translation>Un pulsador con recorrido, y gestos</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="220" />
        <source>Switch %1</source>
        <translation>Pulsador %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="221" />
        <source>Press simulated switch %1</source>
        <translation>Pulsar el pulsador simulado %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="223" />
        <source>Contacts bounce</source>
        <translation>Los contactos rebotan</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="224" />
        <source>A real switch's contacts bounce for a few milliseconds; the robot filters it</source>
        <translation>Los contactos de un pulsador real rebotan unos milisegundos; el robot lo filtra</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="225" />
        <source>Swipe left</source>
        <translation>Barrido a la izquierda</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="226" />
        <source>Swipe right</source>
        <translation>Barrido a la derecha</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="227" />
        <source>Hover</source>
        <translation>Mano quieta</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="228" />
        <source>A hand held still in front of the sensor</source>
        <translation>Una mano quieta ante el sensor</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::LivePanel</name>
    <message>
        <location filename="../app/livepanel.cpp" line="117" />
        <source>Starting</source>
        <translation>Arrancando</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="118" />
        <source>Idle</source>
        <translation>Inactivo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="119" />
        <source>Jogging</source>
        <translation>Movimiento manual</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="120" />
        <source>Moving</source>
        <translation>En movimiento</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="121" />
        <source>Scooping</source>
        <translation>Recogiendo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="122" />
        <source>Carrying</source>
        <translation>Llevando</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="123" />
        <source>Approaching</source>
        <translation>Acercándose</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="124" />
        <source>At the mouth (waiting)</source>
        <translation>En la boca (esperando)</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="125" />
        <source>Eating</source>
        <translation>Comiendo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="126" />
        <source>Returning</source>
        <translation>Volviendo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="127" />
        <source>Held</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="129" />
        <location filename="../app/livereadouts.cpp" line="106" />
        <source>Unknown state</source>
        <translation>Estado desconocido</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="96" />
        <location filename="../app/livereadouts.cpp" line="195" />
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="97" />
        <location filename="../app/livereadouts.cpp" line="117" />
        <source>No spoonful yet</source>
        <translation>Aún no hay cucharadas</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="98" />
        <source>Presence: unknown</source>
        <translation>Presencia: desconocida</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="99" />
        <source>Distance sensor: unknown</source>
        <translation>Sensor de distancia: desconocido</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="100" />
        <source>Settings: unknown</source>
        <translation>Ajustes: desconocidos</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="101" />
        <source>Robot memory: unknown</source>
        <translation>Memoria del robot: desconocida</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="222" />
        <source>Distance: –</source>
        <translation>Distancia: –</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="223" />
        <source>Spoon: –</source>
        <translation>Cuchara: –</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="111" />
        <source>Bowl %1</source>
        <translation>Cuenco %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="112" />
        <source>Bowl %1: %2</source>
        <translation>Cuenco %1: %2</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="114" />
        <source>Last spoonful: bowl %1</source>
        <translation>Última cucharada: cuenco %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="115" />
        <source>Last spoonful: bowl %1 (%2)</source>
        <translation>Última cucharada: cuenco %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="122" />
        <source>Presence: unknown (no sensor reading)</source>
        <translation>Presencia: desconocida (sin lectura del sensor)</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="124" />
        <source>Someone is at the spoon</source>
        <translation>Hay alguien ante la cuchara</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="125" />
        <source>Nobody at the spoon</source>
        <translation>No hay nadie ante la cuchara</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="126" />
        <source>Distance sensor working</source>
        <translation>Sensor de distancia en funcionamiento</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="127" />
        <source>⚠ Distance sensor not answering: the arm will not go to the mouth</source>
        <translation>⚠ El sensor de distancia no responde: el brazo no irá a la boca</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="129" />
        <source>⚠ Unsaved changes: not yet stored on the robot</source>
        <translation>⚠ Cambios sin guardar: aún no se han almacenado en el robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="130" />
        <source>Settings stored on the robot</source>
        <translation>Ajustes almacenados en el robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="132" />
        <source>⚠ The robot's memory was bad at start-up: it is using defaults</source>
        <translation>⚠ La memoria del robot estaba dañada al arrancar: está usando los valores predeterminados</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="133" />
        <source>Robot memory good</source>
        <translation>Memoria del robot correcta</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="194" />
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="227" />
        <source>Distance: %1</source>
        <translation>Distancia: %1</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="228" />
        <source>Distance: nothing in range</source>
        <translation>Distancia: nada al alcance</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="245" />
        <source>Connecting to the robot…</source>
        <translation>Conectando con el robot…</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="246" />
        <source>Reading the robot's settings.</source>
        <translation>Leyendo los ajustes del robot.</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="249" />
        <source>This robot's firmware does not match the console</source>
        <translation>El firmware de este robot no coincide con la consola</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="215" />
        <location filename="../app/livepanel.cpp" line="253" />
        <source>No robot connected</source>
        <translation>Ningún robot conectado</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="230" />
        <source>Spoon: x %1, y %2, z %3</source>
        <translation>Cuchara: x %1, y %2, z %3</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="255" />
        <source>Trying to reach the robot…</source>
        <translation>Intentando contactar con el robot…</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="256" />
        <source>Trying again: %1</source>
        <translation>Reintentando: %1</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="258" />
        <source>Connect to a robot (or the simulated robot) to watch it work.</source>
        <translation>Conéctese a un robot (o al robot simulado) para verlo trabajar.</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="269" />
        <source>Connection</source>
        <translation>Conexión</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="270" />
        <source>Connection details</source>
        <translation>Detalles de la conexión</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="75" />
        <location filename="../app/livereadouts.cpp" line="76" />
        <source>Feeding cycle</source>
        <translation>Ciclo de alimentación</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="77" />
        <source>Cycle state</source>
        <translation>Estado del ciclo</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="78" />
        <source>Bowl and food</source>
        <translation>Cuenco y comida</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="79" />
        <source>Presence</source>
        <translation>Presencia</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="80" />
        <source>Distance sensor</source>
        <translation>Sensor de distancia</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="81" />
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="82" />
        <source>Robot memory</source>
        <translation>Memoria del robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="200" />
        <location filename="../app/livereadouts.cpp" line="201" />
        <source>Joints</source>
        <translation>Articulaciones</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="202" />
        <source>Base</source>
        <translation>Base</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="202" />
        <source>Shoulder</source>
        <translation>Hombro</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="203" />
        <source>Elbow</source>
        <translation>Codo</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="203" />
        <source>Wrist pitch</source>
        <translation>Inclinación de muñeca</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="204" />
        <source>Wrist roll</source>
        <translation>Giro de muñeca</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="204" />
        <source>Gripper</source>
        <translation>Pinza</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="208" />
        <source>%1 joint</source>
        <translation>Articulación: %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="209" />
        <source>%1 angle</source>
        <translation>%1: ángulo</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="210" />
        <source>%1 angle gauge</source>
        <translation>%1: indicador de ángulo</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="211" />
        <source>%1: %2° to %3°</source>
        <translation>%1: de %2° a %3°</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="271" />
        <location filename="../app/livepanel.cpp" line="280" />
        <source>ZX distance</source>
        <translation>Distancia ZX</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="272" />
        <source>sensor units, larger is farther</source>
        <translation>unidades del sensor, mayor = más lejos</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="273" />
        <source>distance</source>
        <translation>distancia</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="274" />
        <source>presence</source>
        <translation>presencia</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="275" />
        <source>mouth stop</source>
        <translation>parada en la boca</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="276" />
        <source>ZX distance plot</source>
        <translation>Gráfica de la distancia ZX</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="278" />
        <source>The ZX sensor's distance over time; the dashed lines are the presence threshold and the taught mouth distance; gaps mean nothing was in range</source>
        <translation>La distancia del sensor ZX a lo largo del tiempo; las líneas discontinuas son el umbral de presencia y la distancia de la boca enseñada; los huecos indican que no había nada al alcance</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="282" />
        <location filename="../app/livepanel.cpp" line="294" />
        <source>Spoon position</source>
        <translation>Posición de la cuchara</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="288" />
        <source>inches</source>
        <translation>pulgadas</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="288" />
        <source>millimetres</source>
        <translation>milímetros</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="289" />
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="290" />
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="291" />
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="292" />
        <source>Spoon position plot</source>
        <translation>Gráfica de la posición de la cuchara</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="293" />
        <source>The spoon tip's x, y and z over time, in the arm's base frame</source>
        <translation>Las coordenadas x, y, z de la punta de la cuchara a lo largo del tiempo, en el sistema de referencia de la base del brazo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="296" />
        <source>Plot &amp;history:</source>
        <translation>&amp;Historial de las gráficas:</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="297" />
        <source>Plot history</source>
        <translation>Historial de las gráficas</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="298" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="299" />
        <source>Plot history in seconds</source>
        <translation>Historial de las gráficas en segundos</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="300" />
        <source>How many seconds the plots show</source>
        <translation>Cuántos segundos muestran las gráficas</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="301" />
        <source>Live view</source>
        <translation>Vista en directo</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="302" />
        <source>Robot state in words</source>
        <translation>Estado del robot en palabras</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::MainWindow</name>
    <message>
        <location filename="../app/mainwindow.cpp" line="113" />
        <source>Stop sent.</source>
        <translation>Parada enviada.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="138" />
        <source>Resumed.</source>
        <translation>Reanudado.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="138" />
        <source>Not resumed: %1.</source>
        <translation>No reanudado: %1.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="238" />
        <source>Keyboard</source>
        <translation>Teclado</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="239" />
        <source>Esc: Stop, from anywhere, even while typing.
Space: Stop, except in a text field, where it types a space.
Enter: press the focused button (Space is Stop).
Ctrl+R: Resume after a stop.
Ctrl+1 ... Ctrl+6: Connect, Live, Teach, Settings, Voice, Traffic.
Tab, Shift+Tab: move between controls; Alt + underlined letter: that control.</source>
        <translation>Esc: Parar, desde cualquier sitio, incluso mientras escribe.
Espacio: Parar, salvo en un campo de texto, donde escribe un espacio.
Intro: pulsa el botón que tiene el foco (Espacio es Parar).
Ctrl+R: Reanudar tras una parada.
Ctrl+1 ... Ctrl+6: Conectar, En directo, Enseñar, Ajustes, Voz, Tráfico.
Tab, Mayús+Tab: pasar de un control a otro; Alt + letra subrayada: ese control.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="245" />
        <source>Ctrl++, Ctrl+-, Ctrl+0: larger, smaller, normal text.</source>
        <translation>Ctrl++, Ctrl+-, Ctrl+0: texto más grande, más pequeño, normal.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="248" />
        <source>About Spoonful Console</source>
        <translation>Acerca de Spoonful Console</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="249" />
        <source>Spoonful Console

Teach, watch and relay voice to a Spoonful feeding robot, or to the simulated one.
Open software.</source>
        <translation>Spoonful Console

Enseñe, vigile y transmita la voz a un robot de alimentación Spoonful, o al simulado.
Software libre.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="257" />
        <source>Spoonful Console</source>
        <translation>Spoonful Console</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Live</source>
        <translation>En directo</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Teach</source>
        <translation>Enseñar</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Settings</source>
        <translation>Ajustes</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="259" />
        <source>Voice</source>
        <translation>Voz</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="259" />
        <source>Traffic</source>
        <translation>Tráfico</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="262" />
        <source>%1 (Ctrl+%2)</source>
        <translation>%1 (Ctrl+%2)</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="265" />
        <source>Views</source>
        <translation>Vistas</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="266" />
        <source>Connection status</source>
        <translation>Estado de la conexión</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="267" />
        <source>Factory PIN: set the module up</source>
        <translation>PIN de fábrica: configure el módulo</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="268" />
        <source>The robot's module may have its factory PIN: go to its set-up</source>
        <translation>Puede que el módulo del robot tenga su PIN de fábrica: vaya a su configuración</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="270" />
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="271" />
        <source>&amp;Stop</source>
        <translation>&amp;Parar</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="271" />
        <source>Esc, Space</source>
        <translation>Esc, Espacio</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="272" />
        <source>R&amp;esume</source>
        <translation>R&amp;eanudar</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="273" />
        <source>Connect to the s&amp;imulated robot</source>
        <translation>Conectar al robot s&amp;imulado</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="274" />
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="275" />
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="276" />
        <source>&amp;View</source>
        <translation>&amp;Vista</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="277" />
        <source>Len&amp;gths in</source>
        <translation>Lon&amp;gitudes en</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="278" />
        <source>&amp;Inches (as the paper)</source>
        <translation>&amp;Pulgadas (como el artículo)</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="279" />
        <source>&amp;Millimetres</source>
        <translation>&amp;Milímetros</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="280" />
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="281" />
        <source>&amp;System language</source>
        <translation>Idioma del &amp;sistema</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="282" />
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="283" />
        <source>&amp;Keyboard</source>
        <translation>&amp;Teclado</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="284" />
        <source>&amp;About</source>
        <translation>&amp;Acerca de</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::PlotExport</name>
    <message>
        <location filename="../app/plotexport.cpp" line="47" />
        <source>Could not save %1: %2</source>
        <translation>No se pudo guardar %1: %2</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="64" />
        <source>Save the plot's data</source>
        <translation>Guardar los datos de la gráfica</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="64" />
        <source>Save the plot's picture</source>
        <translation>Guardar la imagen de la gráfica</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="66" />
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="66" />
        <source>PNG images (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="71" />
        <source>Not saved</source>
        <translation>No guardado</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="121" />
        <source>Could not draw the plot into a picture.</source>
        <translation>No se pudo dibujar la gráfica en una imagen.</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="136" />
        <source>Save data as &amp;CSV...</source>
        <translation>Guardar los datos como &amp;CSV...</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="138" />
        <source>Save picture as &amp;PNG...</source>
        <translation>Guardar la imagen como &amp;PNG...</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::RehearseBox</name>
    <message>
        <location filename="../app/rehearsebox.cpp" line="192" />
        <source>The robot lost its distance sensor: it will not go to the mouth, and holds a spoonful on its way (Fault)</source>
        <translation>El robot perdió su sensor de distancia: no irá a la boca y detiene la cucharada en camino (Fallo)</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="194" />
        <source>The robot has its distance sensor again</source>
        <translation>El robot vuelve a tener su sensor de distancia</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="248" />
        <source>Rehearse</source>
        <translation>Ensayar</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="249" />
        <source>Play the person and the faults on the simulated robot, and watch what the robot does</source>
        <translation>Haga de la persona y de los fallos con el robot simulado, y vea lo que hace el robot</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="250" />
        <source>Rehearsing the person and the faults needs the simulated robot (Connect tab).</source>
        <translation>Para ensayar la persona y los fallos hace falta el robot simulado (pestaña Conectar).</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="251" />
        <source>The person:</source>
        <translation>La persona:</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Eats by themselves</source>
        <translation>Come sola</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Lean in</source>
        <translation>Acercarse</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Eat one spoonful</source>
        <translation>Comer una cucharada</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Draw back</source>
        <translation>Echarse atrás</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Go away</source>
        <translation>Irse</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Come back</source>
        <translation>Volver</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="255" />
        <source>Comes to every spoonful at the mouth, eats and draws back, as the simulated robot starts</source>
        <translation>Acude a cada cucharada en la boca, come y se echa atrás, como al arrancar el robot simulado</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="256" />
        <source>Leans in to the spoon and stays: the robot waits at the mouth while they are there</source>
        <translation>Se acerca a la cuchara y se queda: el robot espera en la boca mientras esté ahí</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="257" />
        <source>Waits for the next spoonful at the mouth, eats it and sits back</source>
        <translation>Espera la próxima cucharada en la boca, la come y se echa atrás</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="258" />
        <source>Sits back, out of reach of the spoon: the robot returns after the draw-back time</source>
        <translation>Se echa atrás, fuera del alcance de la cuchara: el robot vuelve tras el tiempo de retirada</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="259" />
        <source>Leaves: nothing is in front of the sensor</source>
        <translation>Se va: no hay nada delante del sensor</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="260" />
        <source>Sits down again in front of the sensor, not leaning in</source>
        <translation>Vuelve a sentarse delante del sensor, sin acercarse</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="265" />
        <source>Faults:</source>
        <translation>Fallos:</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="266" />
        <source>Distance sensor unplugged</source>
        <translation>Sensor de distancia desconectado</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="267" />
        <source>Pulls the sensor's cable out (checked), or puts it back</source>
        <translation>Saca el cable del sensor (marcado) o lo vuelve a poner</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="268" />
        <source>Reset the robot</source>
        <translation>Reiniciar el robot</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="269" />
        <source>As its reset button or a power dip: the robot starts again, the arm stays where it is</source>
        <translation>Como su botón de reinicio o un corte de tensión: el robot vuelve a arrancar y el brazo se queda donde está</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="270" />
        <source>Rehearsing</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="271" />
        <source>The person</source>
        <translation>La persona</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="272" />
        <source>Faults</source>
        <translation>Fallos</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="273" />
        <source>What the robot did</source>
        <translation>Lo que hizo el robot</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SettingsPanel</name>
    <message>
        <location filename="../app/settingspanel.cpp" line="36" />
        <source>No profile could be opened or made: %1</source>
        <translation>No se pudo abrir ni crear ningún perfil: %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="50" />
        <source>Uploading: %1 of %2 changes sent…</source>
        <translation>Enviando: %1 de %2 cambios…</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="24" />
        <source>Servo &amp;speed:</source>
        <translation>&amp;Velocidad de los servos:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="25" />
        <source>Slower &amp;approach near the mouth:</source>
        <translation>&amp;Acercamiento más lento cerca de la boca:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="27" />
        <source>&amp;Presence threshold (ZX distance):</source>
        <translation>Umbral de presencia (distancia &amp;ZX):</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="28" />
        <source>&amp;Draw-back time:</source>
        <translation>&amp;Tiempo de retirada:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="30" />
        <source>Closest face at the &amp;mouth (ZX distance, 0: off):</source>
        <translation>Cara más próxima en la &amp;boca (distancia ZX, 0: desactivado):</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="31" />
        <source>&amp;Wait at the mouth (0: for ever):</source>
        <translation>E&amp;spera en la boca (0: sin límite):</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="32" />
        <source>&amp;Bowls in use:</source>
        <translation>C&amp;uencos en uso:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="33" />
        <source>&amp;Table plane (height in the base frame):</source>
        <translation>Plano de la &amp;mesa (altura en el sistema de la base):</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="34" />
        <source>Base offset:</source>
        <translation>Desfase de la base:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="35" />
        <source>Shoulder offset:</source>
        <translation>Desfase del hombro:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="36" />
        <source>Elbow offset:</source>
        <translation>Desfase del codo:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="37" />
        <source>Wrist offset:</source>
        <translation>Desfase de la muñeca:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="38" />
        <source>Base direction:</source>
        <translation>Sentido de la base:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="39" />
        <source>Shoulder direction:</source>
        <translation>Sentido del hombro:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="40" />
        <source>Elbow direction:</source>
        <translation>Sentido del codo:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="41" />
        <source>Wrist direction:</source>
        <translation>Sentido de la muñeca:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="42" />
        <source>Accessibility switches:</source>
        <translation>Pulsadores de accesibilidad:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="43" />
        <source>Gestures at the ZX sensor:</source>
        <translation>Gestos ante el sensor ZX:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="44" />
        <source>Switch contact settles within:</source>
        <translation>El contacto del pulsador se asienta en:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="45" />
        <source>Press held to stop the arm:</source>
        <translation>Pulsación mantenida que detiene el brazo:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="46" />
        <source>Scanning: time on each bowl:</source>
        <translation>Barrido: tiempo en cada cuenco:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="47" />
        <source>Hover held to serve:</source>
        <translation>Mano quieta para servir:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="48" />
        <source>Nod toward the bowl (0: none):</source>
        <translation>Gesto hacia el cuenco (0: ninguno):</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="133" />
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="151" />
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="152" />
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="157" />
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="158" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="134" />
        <source> in</source>
        <translation> pulg.</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="164" />
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="91" />
        <source>Profile</source>
        <translation>Perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="93" />
        <source>Profile in use</source>
        <translation>Perfil en uso</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="94" />
        <source>Switch to another profile (person and setting)</source>
        <translation>Cambiar a otro perfil (persona y lugar)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="95" />
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="98" />
        <source>N&amp;otes:</source>
        <translation>N&amp;otas:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="99" />
        <source>Profile name</source>
        <translation>Nombre del perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="100" />
        <source>Person</source>
        <translation>Persona</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="101" />
        <source>Setting, e.g. bed or wheelchair</source>
        <translation>Lugar, p. ej. cama o silla de ruedas</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="102" />
        <source>bed, wheelchair, table…</source>
        <translation>cama, silla de ruedas, mesa…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="103" />
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="105" />
        <source>Name of the new profile</source>
        <translation>Nombre del nuevo perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="106" />
        <source>name</source>
        <translation>nombre</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="108" />
        <source>the robot's values</source>
        <translation>los valores del robot</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="109" />
        <source>a copy of this profile</source>
        <translation>una copia de este perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="110" />
        <source>factory defaults</source>
        <translation>los valores de fábrica</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="111" />
        <source>What the new profile starts from</source>
        <translation>Punto de partida del nuevo perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="112" />
        <source>&amp;Create</source>
        <translation>&amp;Crear</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="113" />
        <source>Create the new profile</source>
        <translation>Crear el nuevo perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="114" />
        <source>&amp;Import…</source>
        <translation>&amp;Importar…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="115" />
        <source>Import a profile file</source>
        <translation>Importar un archivo de perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="116" />
        <source>E&amp;xport…</source>
        <translation>E&amp;xportar…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="117" />
        <source>Export this profile to a file</source>
        <translation>Exportar este perfil a un archivo</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="119" />
        <source>Motion</source>
        <translation>Movimiento</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="119" />
        <source>At the mouth</source>
        <translation>En la boca</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="120" />
        <source>Bowls and table</source>
        <translation>Cuencos y mesa</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="120" />
        <source>Choosing without speech</source>
        <translation>Elegir sin hablar</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="121" />
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="124" />
        <source>Servo reading at which each joint's model angle is zero, and whether the servo turns the model's way (docs/kinematics.md)</source>
        <translation>Lectura del servo a la que el ángulo de cada articulación en el modelo es cero, y si el servo gira en el sentido del modelo (docs/kinematics.md)</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="131" />
        <source>Robot setting "%1", %2 to %3</source>
        <translation>Ajuste del robot "%1", de %2 a %3</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="182" />
        <source>+1 (turns the model's way)</source>
        <translation>+1 (gira en el sentido del modelo)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="172" />
        <source>None</source>
        <translation>Ninguno</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="173" />
        <source>One: the robot offers each bowl in turn, a press serves</source>
        <translation>Uno: el robot ofrece cada cuenco por turno, una pulsación sirve</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="175" />
        <source>Two: one steps through the bowls, the other serves</source>
        <translation>Dos: uno pasa de cuenco en cuenco, el otro sirve</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="178" />
        <source>Off (a person eating moves their head)</source>
        <translation>Desactivados (quien come mueve la cabeza)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="179" />
        <source>On: a swipe chooses a bowl, a held hover serves it</source>
        <translation>Activados: un barrido elige un cuenco, la mano quieta lo sirve</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="183" />
        <source>-1 (mounted the other way round)</source>
        <translation>-1 (montado al revés)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="26" />
        <source>Part of the way taken slowl&amp;y:</source>
        <translation>Parte del recorrido &amp;hecha despacio:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="92" />
        <source>Pro&amp;file:</source>
        <translation>Per&amp;fil:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="96" />
        <source>P&amp;erson:</source>
        <translation>Pe&amp;rsona:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="97" />
        <source>Settin&amp;g:</source>
        <translation>Lu&amp;gar:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="104" />
        <source>New p&amp;rofile:</source>
        <translation>Nuevo &amp;perfil:</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="107" />
        <source>from</source>
        <translation>a partir de</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="60" />
        <source>Detai&amp;ls</source>
        <translation>&amp;Detalles</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="61" />
        <source>Show the differences</source>
        <translation>Mostrar las diferencias</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="62" />
        <source>Ta&amp;ke the robot's values</source>
        <translation>Tomar &amp;los valores del robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="63" />
        <source>Take the robot's values into this profile</source>
        <translation>Copiar los valores del robot en este perfil</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="64" />
        <source>The robot is the source of truth: copy what it holds into this profile</source>
        <translation>El robot es la referencia: copiar en este perfil lo que tiene</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="65" />
        <source>What</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="65" />
        <source>This profile</source>
        <translation>Este perfil</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="66" />
        <source>The robot</source>
        <translation>El robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="67" />
        <source>Differences between this profile and the robot</source>
        <translation>Diferencias entre este perfil y el robot</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="158" />
        <source>&amp;Upload to robot</source>
        <translation>&amp;Enviar al robot</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="159" />
        <source>Upload this profile to the robot and save it there</source>
        <translation>Enviar este perfil al robot y guardarlo allí</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="160" />
        <source>Sends every value and pose that differs, then saves them in the robot's memory</source>
        <translation>Envía cada valor y pose que difiera y después los guarda en la memoria del robot</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="144" />
        <source>The profile folder cannot be read: %1</source>
        <translation>No se puede leer la carpeta de perfiles: %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="146" />
        <source>These files in %1 could not be read and are left as they are:
%2</source>
        <translation>Estos archivos de %1 no se pudieron leer y se dejan como están:
%2</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="89" />
        <source>1 difference with the robot</source>
        <translation>1 diferencia con el robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="90" />
        <source>%1 differences with the robot</source>
        <translation>%1 diferencias con el robot</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="230" />
        <source>The robot has %1</source>
        <translation>En el robot: %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="155" />
        <source>Feeding</source>
        <translation>Alimentación</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="156" />
        <source>Choosing and calibration</source>
        <translation>Elección y calibración</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="157" />
        <source>Profile, lock and firmware</source>
        <translation>Perfil, bloqueo y firmware</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="214" />
        <source>No robot connected: this profile can be edited here and uploaded later.</source>
        <translation>Ningún robot conectado: este perfil se puede editar aquí y enviar más tarde.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="218" />
        <source>Reading the robot's settings…</source>
        <translation>Leyendo los ajustes del robot…</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="221" />
        <source>The robot's firmware does not speak this console's protocol.</source>
        <translation>El firmware del robot no habla el protocolo de esta consola.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="225" />
        <source>The robot holds this profile.</source>
        <translation>El robot tiene los valores de este perfil.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="227" />
        <source>The robot holds other values than this profile: upload the profile, or take the robot's values.</source>
        <translation>El robot tiene valores distintos de los de este perfil: envíe el perfil o tome los valores del robot.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="230" />
        <source>The robot has changes that are not yet in its memory (they are lost at power-off until an upload or "Keep on the robot").</source>
        <translation>El robot tiene cambios que aún no están en su memoria (se pierden al apagarlo, salvo que se envíe el perfil o se use "Conservar en el robot").</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="233" />
        <source>The robot's memory held no valid settings at start-up: it runs on factory defaults.</source>
        <translation>La memoria del robot no tenía ajustes válidos al arrancar: funciona con los valores de fábrica.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="176" />
        <location filename="../app/settinggroupbox.cpp" line="240" />
        <source>Not changed: %1</source>
        <translation>No se cambió: %1</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="257" />
        <source>Not changed yet: %1</source>
        <translation>Aún sin cambiar: %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="193" />
        <source>Profile "%1" created and opened.</source>
        <translation>Perfil "%1" creado y abierto.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="205" />
        <source>Not opened: %1</source>
        <translation>No se abrió: %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="210" />
        <source>Profile "%1" opened.</source>
        <translation>Perfil "%1" abierto.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="217" />
        <source>Import a profile</source>
        <translation>Importar un perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="219" />
        <source>Spoonful profiles (*.json);;All files (*)</source>
        <translation>Perfiles de Spoonful (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="236" />
        <source>Export this profile</source>
        <translation>Exportar este perfil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="239" />
        <source>Spoonful profiles (*.json)</source>
        <translation>Perfiles de Spoonful (*.json)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="257" />
        <source>Not imported: %1</source>
        <translation>No se importó: %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="262" />
        <source>Imported as "%1" and opened.</source>
        <translation>Importado como "%1" y abierto.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="275" />
        <source>Exported to %1.</source>
        <translation>Exportado a %1.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="276" />
        <source>Not exported: %1</source>
        <translation>No se exportó: %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="262" />
        <source>Uploading…</source>
        <translation>Enviando…</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="267" />
        <source>Uploaded: %1.</source>
        <translation>Enviado: %1.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="267" />
        <source>Not uploaded: %1</source>
        <translation>No se envió: %1</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="102" />
        <source>This profile now holds the robot's values.</source>
        <translation>Este perfil tiene ahora los valores del robot.</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="103" />
        <source>Not taken: %1</source>
        <translation>No se tomaron: %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SlowTry</name>
    <message>
        <location filename="../app/slowtry.cpp" line="43" />
        <source>A try is under way: wait for it to end, or stop it.</source>
        <translation>Hay una prueba en curso: espere a que termine o deténgala.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="56" />
        <source>The robot refused the try: %1</source>
        <translation>El robot rechazó la prueba: %1</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="65" />
        <source>Trying at %1 deg/s; the speed goes back to %2 deg/s afterwards.</source>
        <translation>Probando a %1 °/s; después la velocidad vuelve a %2 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="66" />
        <source>Trying at the robot's speed (%1 deg/s).</source>
        <translation>Probando a la velocidad del robot (%1 °/s).</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="78" />
        <source>Could not slow the robot down for the try: %1</source>
        <translation>No se pudo reducir la velocidad del robot para la prueba: %1</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="127" />
        <source>Try over: the speed goes back to %1 deg/s.</source>
        <translation>Prueba terminada: la velocidad vuelve a %1 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="127" />
        <source>Try over.</source>
        <translation>Prueba terminada.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="150" />
        <source>Try over: the speed is back to %1 deg/s.</source>
        <translation>Prueba terminada: la velocidad ha vuelto a %1 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="162" />
        <source>The robot is still at the try speed, %1 deg/s (%2); %3 deg/s goes back as soon as it takes it.</source>
        <translation>El robot sigue a la velocidad de prueba, %1 °/s (%2); %3 °/s vuelve en cuanto la acepte.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SpeechBox</name>
    <message>
        <location filename="../app/speechbox.cpp" line="101" />
        <source>Microphone</source>
        <translation>Micrófono</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="102" />
        <source>&amp;Listen:</source>
        <translation>&amp;Modo de escucha:</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Off</source>
        <translation>Desactivado</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Push to talk</source>
        <translation>Pulsar para hablar</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Hands-free</source>
        <translation>Manos libres</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="107" />
        <source>How the console listens</source>
        <translation>Cómo escucha la consola</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="108" />
        <source>Hold to &amp;talk</source>
        <translation>Man&amp;tener pulsado para hablar</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="109" />
        <source>Hold while speaking</source>
        <translation>Mantener pulsado mientras habla</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="110" />
        <source>&amp;Confidence needed:</source>
        <translation>&amp;Confianza necesaria:</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="111" />
        <source>Below this the console shows what it heard and sends nothing</source>
        <translation>Por debajo de este valor, la consola muestra lo que ha oído y no envía nada</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="112" />
        <source>Confidence needed to send</source>
        <translation>Confianza necesaria para enviar</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="116" />
        <source>Speak c&amp;onfirmations</source>
        <translation>Decir las c&amp;onfirmaciones en voz alta</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="117" />
        <source>Say aloud what the robot does</source>
        <translation>Decir en voz alta lo que hace el robot</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="146" />
        <source>Listening (US English: the only speech model Debian ships).</source>
        <translation>Escuchando (inglés de EE. UU.: el único modelo de voz que incluye Debian).</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="148" />
        <source>Speak a food or "stop"; what is heard is sent as a typed phrase is.</source>
        <translation>Diga una comida o «stop»; lo que se oiga se envía igual que una frase escrita.</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="172" />
        <source>Heard: "%1" (%2 % sure)</source>
        <translation>Se oyó: «%1» (%2 % de certeza)</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="176" />
        <source>serve bowl %1: %2</source>
        <translation>servir el cuenco %1: %2</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="177" />
        <source>stop</source>
        <translation>parar</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="178" />
        <source>resume</source>
        <translation>reanudar</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="179" />
        <source>ask: %1 or %2</source>
        <translation>preguntar: %1 o %2</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="185" />
        <source>Sending: %1</source>
        <translation>Enviando: %1</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="188" />
        <source>Not sent: only %1 % sure of "%2" (%3 % needed)</source>
        <translation>No enviado: solo un %1 % de certeza de «%2» (se necesita un %3 %)</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="191" />
        <source>Not sent: no order in what was heard</source>
        <translation>No enviado: no hay ninguna orden en lo que se oyó</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::StopBar</name>
    <message>
        <location filename="../app/stopbar.cpp" line="59" />
        <source>Starting up: rising slowly to rest</source>
        <translation>Arrancando: sube despacio a reposo</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="62" />
        <source>Ready, at rest</source>
        <translation>Listo, en reposo</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="62" />
        <source>Ready, away from rest</source>
        <translation>Listo, fuera de reposo</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="64" />
        <source>Jogging</source>
        <translation>Movimiento manual</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="66" />
        <source>Moving to a pose</source>
        <translation>Yendo a una postura</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="68" />
        <source>Scooping food</source>
        <translation>Tomando comida</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="68" />
        <source>Scooping %1</source>
        <translation>Tomando %1</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="70" />
        <source>Carrying to the mouth</source>
        <translation>Llevando a la boca</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="70" />
        <source>Carrying %1 to the mouth</source>
        <translation>Llevando %1 a la boca</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="72" />
        <source>Approaching the mouth slowly</source>
        <translation>Acercándose despacio a la boca</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="74" />
        <source>At the mouth, waiting for the person</source>
        <translation>En la boca, esperando a la persona</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="76" />
        <source>Eating: waiting until the person draws back</source>
        <translation>Comiendo: espera a que la persona se retire</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="78" />
        <source>Returning to rest</source>
        <translation>Volviendo a reposo</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="80" />
        <source>Stopped. Resume continues, any other command starts afresh.</source>
        <translation>Parado. Reanudar continúa; cualquier otra orden empieza de nuevo.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="82" />
        <source>Unknown state</source>
        <translation>Estado desconocido</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="157" />
        <source>Not connected: there is no robot to stop.</source>
        <translation>Sin conexión: no hay ningún robot que parar.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="158" />
        <source>Not connected to a robot</source>
        <translation>Sin conexión con un robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="161" />
        <source>Waiting for the robot's status</source>
        <translation>Esperando el estado del robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="221" />
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="222" />
        <source>Stop every joint now (Esc or Space, from anywhere in the window)</source>
        <translation>Detiene ya todas las articulaciones (Esc o Espacio, desde cualquier parte de la ventana)</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="223" />
        <source>Stop the robot</source>
        <translation>Parar el robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="224" />
        <source>Halts every joint at once. Esc or Space does the same.</source>
        <translation>Detiene todas las articulaciones al instante. Esc o Espacio hacen lo mismo.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="225" />
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="226" />
        <source>Continue what the robot was doing before Stop (Ctrl+R)</source>
        <translation>Continúa lo que hacía el robot antes de Parar (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="227" />
        <source>Resume after stop</source>
        <translation>Reanudar tras la parada</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="228" />
        <source>Robot state</source>
        <translation>Estado del robot</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TeachPanel</name>
    <message>
        <location filename="../app/jointjogbox.cpp" line="111" />
        <source>Base</source>
        <translation>Base</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="111" />
        <source>Shoulder</source>
        <translation>Hombro</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="112" />
        <source>Elbow</source>
        <translation>Codo</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="112" />
        <source>Wrist pitch</source>
        <translation>Inclinación de muñeca</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="113" />
        <source>Wrist roll</source>
        <translation>Giro de muñeca</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="113" />
        <source>Gripper</source>
        <translation>Pinza</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="114" />
        <source>Joints</source>
        <translation>Articulaciones</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="116" />
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="117" />
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="118" />
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="119" />
        <source>Move %1 down</source>
        <translation>%1: mover hacia abajo</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="120" />
        <source>Move %1 up</source>
        <translation>%1: mover hacia arriba</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="121" />
        <source>Hold to keep moving %1; let go to stop</source>
        <translation>%1: mantenga pulsado para seguir moviendo; suelte para parar</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="123" />
        <source>%1 angle</source>
        <translation>%1: ángulo</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="124" />
        <source>Drag to move %1; it stops when you let go</source>
        <translation>%1: arrastre para mover; se detiene al soltar</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="125" />
        <source>%1 angle now</source>
        <translation>%1: ángulo actual</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="127" />
        <source>Step:</source>
        <translation>Paso:</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="128" />
        <source>&amp;Fine (%1°)</source>
        <translation>&amp;Fino (%1°)</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="129" />
        <source>&amp;Coarse (%1°)</source>
        <translation>&amp;Grueso (%1°)</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="130" />
        <source>Fine steps of %1 degree</source>
        <translation>Pasos finos de %1 grado</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="131" />
        <source>Coarse steps of %1 degrees</source>
        <translation>Pasos gruesos de %1 grados</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="132" />
        <source>Keys: 1-6 choose a joint; Left/Right or -/+ move it (Shift with the arrows: coarse steps). Holding a button or key keeps the joint moving; letting go stops it.</source>
        <translation>Teclas: 1-6 eligen una articulación; Izquierda/Derecha o -/+ la mueven (Mayús con las flechas: pasos gruesos). Mantener pulsado un botón o una tecla sigue moviendo la articulación; al soltarlo, se detiene.</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="88" />
        <source>Move the spoon (kept at its angle)</source>
        <translation>Mover la cuchara (manteniendo su ángulo)</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="89" />
        <source>S&amp;tep:</source>
        <translation>Pa&amp;so:</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="93" />
        <source>Spoon step size</source>
        <translation>Tamaño del paso de la cuchara</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="94" />
        <source>&amp;Up</source>
        <translation>&amp;Arriba</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="95" />
        <source>&amp;Down</source>
        <translation>Aba&amp;jo</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="96" />
        <source>Towards the &amp;mouth</source>
        <translation>Hacia la &amp;boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="97" />
        <source>&amp;Away from the mouth</source>
        <translation>&amp;Lejos de la boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="98" />
        <source>&amp;Left</source>
        <translation>&amp;Izquierda</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="99" />
        <source>&amp;Right</source>
        <translation>&amp;Derecha</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="100" />
        <source>Le&amp;vel the spoon</source>
        <translation>Ni&amp;velar la cuchara</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="101" />
        <source>Spoon up</source>
        <translation>Cuchara hacia arriba</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="102" />
        <source>Spoon down</source>
        <translation>Cuchara hacia abajo</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="103" />
        <source>Spoon towards the mouth</source>
        <translation>Cuchara hacia la boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="104" />
        <source>Spoon away from the mouth</source>
        <translation>Cuchara lejos de la boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="105" />
        <source>Spoon to the robot's left</source>
        <translation>Cuchara hacia la izquierda del robot</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="106" />
        <source>Spoon to the robot's right</source>
        <translation>Cuchara hacia la derecha del robot</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="107" />
        <source>Level the spoon</source>
        <translation>Nivelar la cuchara</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="108" />
        <source>To the robot's left, looking from the robot towards the mouth</source>
        <translation>Hacia la izquierda del robot, mirando desde el robot hacia la boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="109" />
        <source>To the robot's right, looking from the robot towards the mouth</source>
        <translation>Hacia la derecha del robot, mirando desde el robot hacia la boca</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="110" />
        <source>Turn the spoon level without moving its tip</source>
        <translation>Poner la cuchara horizontal sin mover su punta</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="111" />
        <source>Spoon position</source>
        <translation>Posición de la cuchara</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="131" />
        <source>Spoon tip: x %1, y %2, z %3%4; pitch %5° (0 is level)</source>
        <translation>Punta de la cuchara: x %1, y %2, z %3%4; inclinación %5° (0 es horizontal)</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="49" />
        <source>Save the present pose</source>
        <translation>Guardar la pose actual</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="50" />
        <source>&amp;Pose:</source>
        <translation>&amp;Pose:</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="76" />
        <source>approach</source>
        <translation>aproximación</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="76" />
        <source>dip</source>
        <translation>inmersión</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="77" />
        <source>scoop</source>
        <translation>recogida</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="77" />
        <source>lift</source>
        <translation>elevación</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="72" />
        <source>Rest</source>
        <translation>Reposo</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="74" />
        <source>Mouth</source>
        <translation>Boca</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="132" />
        <location filename="../core/profilewords.cpp" line="78" />
        <source>Bowl %1: %2</source>
        <translation>Cuenco %1: %2</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="53" />
        <source>Pose to save or try</source>
        <translation>Pose que guardar o probar</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="54" />
        <source>&amp;Save pose</source>
        <translation>G&amp;uardar pose</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="55" />
        <source>Save the arm's present pose to the chosen pose</source>
        <translation>Guardar la pose actual del brazo en la pose elegida</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="56" />
        <source>The feeding cycles that use this pose are checked first: reachable, within the joint limits, above the table, spoon level while carrying food</source>
        <translation>Antes se comprueban los ciclos de alimentación que usan esta pose: alcanzable, dentro de los límites de las articulaciones, por encima de la mesa, cuchara horizontal al llevar comida</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="58" />
        <source>A saved pose goes to the robot's working memory and to this console's profile. "Keep on the robot" stores everything in the robot's memory.</source>
        <translation>Una pose guardada va a la memoria de trabajo del robot y al perfil de esta consola. "Conservar en el robot" almacena todo en la memoria del robot.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="39" />
        <source>Food names</source>
        <translation>Nombres de las comidas</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="40" />
        <source>Send &amp;names</source>
        <translation>Enviar &amp;nombres</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="41" />
        <source>Send the changed food names to the robot</source>
        <translation>Enviar al robot los nombres de comida cambiados</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="86" />
        <source>Try it</source>
        <translation>Probar</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="87" />
        <source>Tr&amp;y speed:</source>
        <translation>Velocidad de p&amp;rueba:</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="88" />
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="89" />
        <source>Speed for trying</source>
        <translation>Velocidad para las pruebas</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="90" />
        <source>&amp;Go to the chosen pose</source>
        <translation>Ir a la pose &amp;elegida</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="91" />
        <source>Go slowly to the chosen pose</source>
        <translation>Ir despacio a la pose elegida</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="92" />
        <source>&amp;Bowl:</source>
        <translation>Cuen&amp;co:</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="95" />
        <source>Try a &amp;whole cycle</source>
        <translation>Probar un ciclo co&amp;mpleto</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="111" />
        <source>The robot still runs at the try speed, %1 deg/s: its own speed, %2 deg/s, goes back as soon as it takes it.</source>
        <translation>El robot sigue a la velocidad de prueba, %1 °/s: su propia velocidad, %2 °/s, vuelve en cuanto la acepte.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="131" />
        <source>Bowl %1</source>
        <translation>Cuenco %1</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="168" />
        <source>Keep on the robot</source>
        <translation>Conservar en el robot</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="169" />
        <source>The robot runs at the try speed, %1 deg/s, not its own %2 deg/s. Keeping now would store %1 deg/s as its speed.</source>
        <translation>El robot va a la velocidad de prueba, %1 °/s, no a la suya, %2 °/s. Conservar ahora guardaría %1 °/s como su velocidad.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="175" />
        <source>Put %1 deg/s back, then keep</source>
        <translation>Volver a %1 °/s y conservar</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="177" />
        <source>Keep %1 deg/s</source>
        <translation>Conservar %1 °/s</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="200" />
        <source>Not stored: the speed could not be put back: %1</source>
        <translation>No guardado: no se pudo volver a la velocidad: %1</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="94" />
        <source>Bowl to try</source>
        <translation>Cuenco para la prueba</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="96" />
        <source>Try a whole feeding cycle slowly</source>
        <translation>Probar despacio un ciclo de alimentación completo</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="97" />
        <source>&amp;Keep on the robot</source>
        <translation>C&amp;onservar en el robot</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="98" />
        <source>Store everything the robot holds now in its memory</source>
        <translation>Almacenar en su memoria todo lo que el robot tiene ahora</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="99" />
        <source>A try lowers the robot's speed to the try speed, runs the pose or the cycle, and puts the speed back when it is over (the cycle is done, the move arrived, or the arm is idle again). Stop works as always.</source>
        <translation>Una prueba baja la velocidad del robot a la velocidad de prueba, ejecuta la pose o el ciclo y restablece la velocidad al terminar (el ciclo ha acabado, el movimiento ha llegado o el brazo vuelve a estar inactivo). Parar funciona como siempre.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="175" />
        <source>No robot connected: connect one to teach it.</source>
        <translation>Ningún robot conectado: conecte uno para enseñarle.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="179" />
        <source>Connecting to the robot…</source>
        <translation>Conectando con el robot…</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="182" />
        <source>This robot's firmware does not speak this console's protocol: see the connection.</source>
        <translation>El firmware de este robot no habla el protocolo de esta consola: consulte la conexión.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="186" />
        <source>Waiting for the robot's status…</source>
        <translation>Esperando el estado del robot…</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="188" />
        <source>The robot is starting up (a slow move to rest); jogging works once it is done.</source>
        <translation>El robot está arrancando (un movimiento lento a reposo); el movimiento paso a paso funcionará cuando termine.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="190" />
        <source>Ready. Selected joint: %1.</source>
        <translation>Listo. Articulación seleccionada: %1.</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="150" />
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="220" />
        <source>The robot stopped jogging: the jog lines stopped coming in time.</source>
        <translation>El robot dejó de moverse paso a paso: las órdenes de movimiento no llegaron a tiempo.</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="77" />
        <source>The robot holds: %1</source>
        <translation>El robot tiene: %1</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="45" />
        <source>Joint %1 is at its limit.</source>
        <translation>La articulación %1 está en su límite.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="46" />
        <source>The robot refused the jog: %1</source>
        <translation>El robot rechazó el movimiento paso a paso: %1</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="44" />
        <source>The robot refused the move: %1</source>
        <translation>El robot rechazó el movimiento: %1</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="168" />
        <source>Not moved: %1</source>
        <translation>No se movió: %1</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="94" />
        <source>Not saved: %1</source>
        <translation>No se guardó: %1</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="98" />
        <source>Saved the present pose as "%1" on the robot.</source>
        <translation>Pose actual guardada como "%1" en el robot.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="68" />
        <source>The robot has these names already.</source>
        <translation>El robot ya tiene estos nombres.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="76" />
        <source>Food names not sent: %1</source>
        <translation>Nombres de comida no enviados: %1</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="85" />
        <source>bowl %1 "%2"</source>
        <translation>cuenco %1 «%2»</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="86" />
        <source>The robot has the food names: %1.</source>
        <translation>El robot tiene los nombres de comida: %1.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="216" />
        <source>Stored: the robot keeps what it holds now after power-off.</source>
        <translation>Almacenado: el robot conserva lo que tiene ahora aunque se apague.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="217" />
        <source>Not stored: %1</source>
        <translation>No se almacenó: %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TextSizeMenu</name>
    <message>
        <location filename="../app/textsize.cpp" line="90" />
        <source>&amp;Text size</source>
        <translation>&amp;Tamaño del texto</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="91" />
        <source>&amp;Larger text</source>
        <translation>Texto más &amp;grande</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="92" />
        <source>&amp;Smaller text</source>
        <translation>Texto más &amp;pequeño</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="93" />
        <source>&amp;Normal text</source>
        <translation>Texto &amp;normal</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TracePlot</name>
    <message>
        <location filename="../app/traceplot.cpp" line="295" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="349" />
        <source>now</source>
        <translation>ahora</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="349" />
        <source>-%1 s</source>
        <translation>-%1 s</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="368" />
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TrafficView</name>
    <message>
        <location filename="../app/trafficview.cpp" line="259" />
        <source>Could not save %1: %2</source>
        <translation>No se pudo guardar %1: %2</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="272" />
        <source>Save the traffic</source>
        <translation>Guardar el tráfico</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="272" />
        <source>Text files (*.txt)</source>
        <translation>Archivos de texto (*.txt)</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="277" />
        <source>Not saved</source>
        <translation>No guardado</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/trafficview.cpp" line="283" />
        <source>Paused: %n new line(s) not shown</source>
        <translation>
            <numerusform>En pausa: %n línea nueva sin mostrar</numerusform>
            <numerusform>En pausa: %n líneas nuevas sin mostrar</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="285" />
        <source>Paused</source>
        <translation>En pausa</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/trafficview.cpp" line="287" />
        <source>%n line(s) kept (at most %1)</source>
        <translation>
            <numerusform>%n línea guardada (como máximo %1)</numerusform>
            <numerusform>%n líneas guardadas (como máximo %1)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="292" />
        <source>Hide &amp;status lines</source>
        <translation>Ocultar líneas de e&amp;stado</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="293" />
        <source>Hide the robot's 20 Hz status telemetry, so that commands and replies stand out</source>
        <translation>Oculta la telemetría de estado del robot (20 Hz), para que destaquen las órdenes y las respuestas</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="294" />
        <source>Hide status telemetry lines</source>
        <translation>Ocultar las líneas de telemetría de estado</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="295" />
        <source>Contin&amp;ue</source>
        <translation>C&amp;ontinuar</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="295" />
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="296" />
        <source>Freeze the view; lines are still recorded meanwhile</source>
        <translation>Congela la vista; mientras tanto las líneas se siguen registrando</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="297" />
        <source>Pause the traffic view</source>
        <translation>Pausar la vista del tráfico</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="298" />
        <source>Cl&amp;ear</source>
        <translation>&amp;Borrar</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="299" />
        <source>Clear the traffic view</source>
        <translation>Borrar la vista del tráfico</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="300" />
        <source>&amp;Copy</source>
        <translation>&amp;Copiar</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="301" />
        <source>Copy the selected lines, or all lines shown when nothing is selected</source>
        <translation>Copia las líneas seleccionadas, o todas las mostradas si no hay selección</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="302" />
        <source>Copy traffic lines</source>
        <translation>Copiar las líneas del tráfico</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="303" />
        <source>&amp;Decode them</source>
        <translation>&amp;Descodificarlas</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="304" />
        <source>Show each status line as its fields: state, joint angles in degrees, ZX distance and flags</source>
        <translation>Mostrar cada línea de estado por campos: estado, ángulos de las articulaciones en grados, distancia ZX e indicadores</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="305" />
        <source>Decode status lines into fields</source>
        <translation>Descodificar las líneas de estado en campos</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="306" />
        <source>Sa&amp;ve...</source>
        <translation>Guar&amp;dar...</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="307" />
        <source>Save every kept line, status lines included, to a text file</source>
        <translation>Guardar todas las líneas conservadas, incluidas las de estado, en un archivo de texto</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="308" />
        <source>Save the traffic to a file</source>
        <translation>Guardar el tráfico en un archivo</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="309" />
        <source>Protocol traffic</source>
        <translation>Tráfico del protocolo</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="310" />
        <source>Lines sent to the robot are marked with a right arrow, lines received with a left arrow</source>
        <translation>Las líneas enviadas al robot llevan una flecha hacia la derecha, las recibidas una flecha hacia la izquierda</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::UnlockBox</name>
    <message>
        <location filename="../app/unlockbox.cpp" line="18" />
        <source>Setup lock</source>
        <translation>Bloqueo de la configuración</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="28" />
        <source>Caregiver code</source>
        <translation>Código de cuidador</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="33" />
        <source>New caregiver code</source>
        <translation>Nuevo código de cuidador</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="34" />
        <source>Remember for this profile (kept on this computer)</source>
        <translation>Recordar para este perfil (se guarda en este ordenador)</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="37" />
        <source>Unlock</source>
        <translation>Desbloquear</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="40" />
        <source>Lock now</source>
        <translation>Bloquear ahora</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="43" />
        <source>Set code</source>
        <translation>Fijar código</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="56" />
        <source>Code:</source>
        <translation>Código:</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="60" />
        <source>New code:</source>
        <translation>Nuevo código:</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="95" />
        <source>No caregiver code is set: anyone paired with the robot can move the arm and change its setup. Set a code below.</source>
        <translation>No hay ningún código de cuidador: cualquiera que esté emparejado con el robot puede mover el brazo y cambiar su configuración. Fije un código abajo.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="99" />
        <source>Locked: enter the caregiver code to move the arm by hand or change the setup. Orders and stop work without it.</source>
        <translation>Bloqueado: introduzca el código de cuidador para mover el brazo a mano o cambiar la configuración. Las órdenes y la parada funcionan sin él.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="103" />
        <source>Unlocked for this session; the robot locks again after about 10 minutes unused.</source>
        <translation>Desbloqueado para esta sesión; el robot se vuelve a bloquear tras unos 10 minutos sin uso.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="106" />
        <source>The robot's record of the code is damaged: nothing unlocks it. Switch the robot off and on, and set a new code during its first 4 seconds (docs/protocol.md).</source>
        <translation>El registro del código en el robot está dañado: nada lo desbloquea. Apague y encienda el robot y fije un código nuevo durante sus primeros 4 segundos (docs/protocol.md).</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="110" />
        <source>Not connected.</source>
        <translation>Sin conexión.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="117" />
        <source>(none yet)</source>
        <translation>(ninguno todavía)</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="138" />
        <location filename="../app/unlockbox.cpp" line="149" />
        <source>A code is %1 to %2 characters, no spaces.</source>
        <translation>Un código tiene de %1 a %2 caracteres, sin espacios.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="141" />
        <source>Unlocked.</source>
        <translation>Desbloqueado.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="158" />
        <source>The code is removed: the setup is open.</source>
        <translation>Se ha quitado el código: la configuración queda abierta.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="158" />
        <source>The code is set.</source>
        <translation>El código se ha fijado.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::VoicePanel</name>
    <message>
        <location filename="../app/voicepanel.cpp" line="127" />
        <source>&amp;Phrase:</source>
        <translation>&amp;Frase:</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="128" />
        <source>Phrase to send to the robot</source>
        <translation>Frase que enviar al robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="129" />
        <source>e.g. I want soup</source>
        <translation>p. ej. quiero sopa</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="130" />
        <source>What a phone's voice app would send; Enter sends it</source>
        <translation>Lo que enviaría la aplicación de voz de un teléfono; Intro la envía</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="131" />
        <source>&amp;Send</source>
        <translation>&amp;Enviar</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="132" />
        <source>Send the phrase to the robot</source>
        <translation>Enviar la frase al robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="133" />
        <source>The robot will read:</source>
        <translation>El robot entenderá:</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="134" />
        <source>What the robot will make of the phrase</source>
        <translation>Lo que el robot entenderá de la frase</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="135" />
        <source>&amp;History</source>
        <translation>&amp;Historial</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Phrase</source>
        <translation>Frase</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Understood as</source>
        <translation>Entendido como</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Reply</source>
        <translation>Respuesta</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>What followed</source>
        <translation>Qué ocurrió después</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="137" />
        <source>Phrases sent and what the robot did</source>
        <translation>Frases enviadas y lo que hizo el robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="138" />
        <source>C&amp;lear history</source>
        <translation>&amp;Borrar historial</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="139" />
        <source>Clear the history</source>
        <translation>Borrar el historial</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="158" />
        <source>Type what the person would say. The robot matches it against its food names as it would a phone's voice app.</source>
        <translation>Escriba lo que diría la persona. El robot lo compara con sus nombres de comida, como haría con la aplicación de voz de un teléfono.</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="160" />
        <source>No robot connected: phrases can be sent once a robot is connected.</source>
        <translation>Ningún robot conectado: podrá enviar frases cuando haya un robot conectado.</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="167" />
        <source>too long: the robot takes at most %1 bytes</source>
        <translation>demasiado larga: el robot admite como máximo %1 bytes</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="169" />
        <source>bowl %1: %2</source>
        <translation>cuenco %1: %2</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="170" />
        <source>stop</source>
        <translation>parar</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="171" />
        <source>resume</source>
        <translation>reanudar</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="172" />
        <source>none: no food name is close</source>
        <translation>nada: ningún nombre de comida se parece</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="173" />
        <source>ambiguous: %1 or %2</source>
        <translation>ambigua: %1 o %2</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="174" />
        <source>nothing to send</source>
        <translation>nada que enviar</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="175" />
        <source>refused: the phrase says no to a food, so nothing moves</source>
        <translation>rechazada: la frase dice no a una comida, así que nada se mueve</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="176" />
        <source>refused: the text is damaged (not valid UTF-8)</source>
        <translation>rechazada: el texto está dañado (no es UTF-8 válido)</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="187" />
        <source>(no robot connected: its food names are not known)</source>
        <translation>(ningún robot conectado: no se conocen sus nombres de comida)</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="211" />
        <source>sent…</source>
        <translation>enviada…</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="234" />
        <source>error %1: %2</source>
        <translation>error %1: %2</translation>
    </message>
</context>
</TS>