<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.teddyx</groupId>
    <artifactId>teddyx-parent</artifactId>
    <version>0.1.0</version>
  </parent>

  <artifactId>teddyx-app</artifactId>
  <name>TeddyX app</name>
  <description>Geometry pipeline, haptics, Swing + JOGL user interface and command line.</description>

  <dependencies>
    <dependency>
      <groupId>org.teddyx</groupId>
      <artifactId>falcon-jni</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt-main</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all-main</artifactId>
    </dependency>
    <dependency>
      <groupId>org.ode4j</groupId>
      <artifactId>core</artifactId>
    </dependency>
    <dependency>
      <!-- Least-squares solves of the per-vertex quadric fits (QR, not the normal equations). -->
      <groupId>org.ejml</groupId>
      <artifactId>ejml-ddense</artifactId>
    </dependency>
    <dependency>
      <!-- The command line's option parsing and usage text (annotations read by reflection). -->
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.locationtech.jts</groupId>
      <artifactId>jts-core</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- JMH benchmarks live beside the tests (src/test/java/org/teddyx/bench): ./teddyx bench jmh -->
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>false</filtering>
      </resource>
      <resource>
        <directory>src/main/resources-filtered</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <executions>
          <execution>
            <!-- The JMH annotation processor runs on the test sources only. -->
            <id>default-testCompile</id>
            <configuration>
              <annotationProcessorPaths>
                <path>
                  <groupId>org.openjdk.jmh</groupId>
                  <artifactId>jmh-generator-annprocess</artifactId>
                  <version>${jmh.version}</version>
                </path>
              </annotationProcessorPaths>
              <compilerArgs combine.self="override">
                <arg>-Xlint:all,-processing</arg>
                <arg>-Werror</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.teddyx.cli.Main</mainClass>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <!-- target/lib holds the run-time class path the launcher and the manifest use. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>copy-runtime-dependencies</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- Two test JVMs side by side for what needs no display; each has its own HDAL and servo
           thread, and its own native-library cache. What drives or captures the X display runs
           after them in one JVM: two robots would fight over the keyboard focus. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <forkCount>2</forkCount>
          <reuseForks>true</reuseForks>
          <systemPropertyVariables>
            <teddyx.falcon.cache>${project.build.directory}/native-cache-${surefire.forkNumber}</teddyx.falcon.cache>
          </systemPropertyVariables>
          <excludes>
            <exclude>org/teddyx/ui/**</exclude>
            <exclude>org/teddyx/render/**</exclude>
            <exclude>**/RenderBenchTest.java</exclude>
            <exclude>**/LiveGraphicsTest.java</exclude>
          </excludes>
        </configuration>
        <executions>
          <execution>
            <id>display-tests</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <forkCount>1</forkCount>
              <excludes combine.self="override"/>
              <includes>
                <include>org/teddyx/ui/**/*Test.java</include>
                <include>org/teddyx/render/**/*Test.java</include>
                <include>**/RenderBenchTest.java</include>
                <include>**/LiveGraphicsTest.java</include>
              </includes>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
